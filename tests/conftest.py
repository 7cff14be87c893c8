"""Shared pytest fixtures.

Tests import `assemplanner` from the installed package (pytest runs with
--import-mode=importlib and the repository root is not put on sys.path), so the
packaged data is what gets tested. Helper modules beside this file (the scripted
LLM server, document writers) are importable by their bare names.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent
REPO = TESTS.parent

sys.path.insert(0, str(TESTS))
from shared_data import datasets_dir, require  # noqa: E402  (beside this file)

# The shared datasets (see tests/shared_data.py): $ASSEMPLANNER_SHARED, else ../shared.
SHARED = datasets_dir()
PAPER = SHARED / "assemplanner-paper"
# Never let a test touch the user's own knowledge base or model settings.
for _name in (
    "ASSEMPLANNER_KB", "ASSEMPLANNER_MODEL", "ASSEMPLANNER_ENDPOINT", "ASSEMPLANNER_ENDPOINT_QUERY",
    "ASSEMPLANNER_ENDPOINT_UPDATE", "ASSEMPLANNER_API_BASE", "ASSEMPLANNER_API_KEY", "ASSEMPLANNER_LLM_CACHE",
    "ASSEMPLANNER_LLM_TIMEOUT", "ASSEMPLANNER_LOCK_TIMEOUT",
):
    os.environ.pop(_name, None)
os.environ["LITELLM_LOCAL_MODEL_COST_MAP"] = "True"
# A `python -c` child started from the repository root would otherwise import the source tree's
# assemplanner/ (the current directory comes first on sys.path), which lacks the top-level cli/
# and the compiled search cores of the installed package: children test the installed one too.
os.environ["PYTHONSAFEPATH"] = "1"


@pytest.fixture(autouse=True)
def _isolated_home(tmp_path_factory, monkeypatch):
    """The packaged default KB builds its store under ASSEMPLANNER_HOME; keep it per test session."""
    home = tmp_path_factory.getbasetemp() / "assemplanner-home"
    monkeypatch.setenv("ASSEMPLANNER_HOME", str(home))


@pytest.fixture
def paper_dir() -> Path:
    """The paper's data: vendored copies under benchmarks/data (shipped with the repository)."""
    return REPO / "benchmarks" / "data" / "assemplanner-paper"


def pytest_configure(config):
    config.addinivalue_line("markers", "shared_data(name): needs the shared dataset `name` "
                            "(skipped when missing, a failure in CI; see tests/shared_data.py)")


def pytest_runtest_setup(item):
    for mark in item.iter_markers("shared_data"):
        require(mark.args[0])
