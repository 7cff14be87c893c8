"""Where the tests find the shared datasets (`../shared/datasets` of the README), and what
happens when they are missing.

`ASSEMPLANNER_SHARED` names the shared folder (the one holding `datasets/`, or `datasets/`
itself); without it the folder is `../shared` beside the clone. A test that needs a dataset
is marked `@needs_shared("salbp")`: when the dataset is missing it is skipped with a reason
saying how to point at it, except in CI (`CI=true`), where a missing dataset is a failure,
never a silent skip.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def datasets_dir() -> Path:
    env = os.environ.get("ASSEMPLANNER_SHARED")
    root = Path(env).expanduser() if env else REPO.parent / "shared"
    return root if root.name == "datasets" and not (root / "datasets").is_dir() else root / "datasets"


def dataset(name: str) -> Path:
    """The path of a shared dataset (it may not exist: see `require`)."""
    return datasets_dir() / name


def in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")


def require(name: str) -> Path:
    """The dataset's path; skip (or, in CI, fail) the calling test when it is missing."""
    path = dataset(name)
    if path.is_dir():
        return path
    why = (f"shared dataset {name!r} not found at {path} "
           "(set ASSEMPLANNER_SHARED to the shared folder that holds datasets/)")
    if in_ci():
        pytest.fail(why + "; in CI a missing dataset is a failure", pytrace=False)
    pytest.skip(why)


def needs_shared(name: str):
    """Mark a test as needing the shared dataset `name` (checked by conftest before it runs)."""
    return pytest.mark.shared_data(name)


SALBP = dataset("salbp")
