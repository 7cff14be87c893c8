"""Only the compiled search cores live here; everything else is in pyproject.toml.

The extensions are optional: without a C compiler the package installs and
`assemplanner.balance.search` and `assemplanner.balance.tabu` fall back to their pure-Python
searches (same answers, slower).
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "assemplanner.balance._bbr",
            ["assemplanner/balance/_bbr.c"],
            depends=["assemplanner/balance/_core.h"],
            extra_compile_args=["-O3", "-std=gnu99", "-Wall", "-Wno-unused-function"],
            optional=True,
        ),
        Extension(
            "assemplanner.balance._tabu",
            ["assemplanner/balance/_tabu.c"],
            depends=["assemplanner/balance/_core.h"],
            extra_compile_args=["-O3", "-std=gnu99", "-Wall"],
            optional=True,
        ),
    ]
)
