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
SHARED = (REPO.parent / "shared" / "datasets").resolve()
PAPER = SHARED / "assemplanner-paper"

sys.path.insert(0, str(TESTS))
# Never let a test touch the user's own knowledge base or model settings.
for _name in (
    "ASSEMPLANNER_KB", "ASSEMPLANNER_MODEL", "ASSEMPLANNER_ENDPOINT", "ASSEMPLANNER_ENDPOINT_QUERY",
    "ASSEMPLANNER_ENDPOINT_UPDATE", "ASSEMPLANNER_API_BASE", "ASSEMPLANNER_API_KEY", "ASSEMPLANNER_LLM_CACHE",
    "ASSEMPLANNER_LLM_TIMEOUT", "ASSEMPLANNER_LOCK_TIMEOUT",
):
    os.environ.pop(_name, None)
os.environ["LITELLM_LOCAL_MODEL_COST_MAP"] = "True"


@pytest.fixture(autouse=True)
def _isolated_home(tmp_path_factory, monkeypatch):
    """The packaged default KB builds its store under ASSEMPLANNER_HOME; keep it per test session."""
    home = tmp_path_factory.getbasetemp() / "assemplanner-home"
    monkeypatch.setenv("ASSEMPLANNER_HOME", str(home))


@pytest.fixture
def paper_dir() -> Path:
    """The paper's data: vendored copies under benchmarks/data (shipped with the repository)."""
    return REPO / "benchmarks" / "data" / "assemplanner-paper"
