"""Packaging: the hand-kept package list, package data, and a light start-up."""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib
from pathlib import Path

import assemplanner

REPO = Path(__file__).resolve().parents[1]


def test_package_list_matches_the_tree():
    listed = set(tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    on_disk = {
        ".".join(p.parent.relative_to(REPO).parts)
        for p in (REPO / "assemplanner").rglob("__init__.py")
        if "__pycache__" not in p.parts
    }
    assert on_disk | {"assemplanner.default_kb", "assemplanner.default_scenes", "assemplanner.bench_data"} == listed


def test_installed_package_carries_the_default_kb():
    from assemplanner.knowledge.store import packaged_kb_documents

    names = [p.name for p in packaged_kb_documents()]
    assert "prv1.md" in names


def test_start_up_imports_nothing_heavy():
    code = (
        "import sys, json; import assemplanner.cli.main;"
        "print(json.dumps(sorted(m for m in ('litellm', 'pybullet', 'ortools', 'rdflib', 'numpy', 'pyoxigraph', 'rich') if m in sys.modules)))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert json.loads(out) == []


def test_version():
    from kbtools import cli

    assert cli("--version").stdout.strip() == f"assemplanner {assemplanner.__version__}"
