"""Only the compiled search core lives here; everything else is in pyproject.toml.

The extension is optional: without a C compiler the package installs and
`assemplanner.balance.search` falls back to its pure-Python search (same answers, slower).
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "assemplanner.balance._bbr",
            ["assemplanner/balance/_bbr.c"],
            extra_compile_args=["-O3", "-std=gnu99", "-Wall", "-Wno-unused-function"],
            optional=True,
        )
    ]
)
