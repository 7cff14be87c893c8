"""Where the benchmark harnesses find their data: `benchmarks/data` of the repository.

A regular install ships it as package data (`assemplanner.bench_data`, mapped from
`benchmarks/data` in pyproject.toml); a source tree or an editable install reads it in
place; `ASSEMPLANNER_BENCH_DATA` points at another copy. Never the working directory, so
`bench balance` and `bench qa` run from any folder.
"""

from __future__ import annotations

import os
from pathlib import Path

ENV = "ASSEMPLANNER_BENCH_DATA"


def data_dir() -> Path:
    """The folder holding `valve/` and `assemplanner-paper/`."""
    env = os.environ.get(ENV)
    if env:
        return Path(env).expanduser()
    package = Path(__file__).resolve().parents[1]  # .../assemplanner
    for candidate in (package / "bench_data", package.parent / "benchmarks" / "data"):
        if (candidate / "valve").is_dir():
            return candidate
    from assemplanner.errors import InputError

    raise InputError(f"the benchmark data is missing (looked in {package / 'bench_data'}); "
                     f"reinstall assemplanner or set {ENV} to a copy of benchmarks/data", ENV)
