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
    on_disk |= {"assemplanner.cli" + "".join("." + part for part in p.parent.relative_to(REPO / "cli").parts)
                for p in (REPO / "cli").rglob("__init__.py") if "__pycache__" not in p.parts}
    assert on_disk | {"assemplanner.default_kb", "assemplanner.default_scenes", "assemplanner.bench_data"} == listed


def test_the_cli_is_installed_from_the_top_level_folder():
    """The command-line layer lives in cli/ (issue 14, item 17) and is imported as assemplanner.cli."""
    import assemplanner.cli.main

    assert not (REPO / "assemplanner" / "cli").exists()
    assert Path(assemplanner.cli.main.__file__).name == "main.py"
    assert Path(assemplanner.cli.main.__file__).parent.name == "cli"
    assert {p.name for p in (REPO / "cli").glob("*.py")} == {
        p.name for p in Path(assemplanner.cli.main.__file__).parent.glob("*.py")}


def test_the_library_never_imports_the_cli():
    """The CLI is thin over the library: no module of assemplanner/ imports assemplanner.cli."""
    import ast

    offenders = []
    for path in (REPO / "assemplanner").rglob("*.py"):
        if path.name == "__main__.py":  # `python -m assemplanner` is an entry point, like the console script
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            offenders += [f"{path.relative_to(REPO)}:{node.lineno}" for n in names
                          if n == "assemplanner.cli" or n.startswith("assemplanner.cli.")]
    assert offenders == []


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
