"""Helpers for knowledge-base tests: run the real console script, write documents, compare graphs."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

EXE = shutil.which("assemplanner", path=os.path.dirname(sys.executable)) or shutil.which("assemplanner")


def cli(*args: str, cwd: Path | None = None, env: dict | None = None, input: str | None = None, timeout: float = 120):
    """Run `assemplanner ARGS` as a user would; returns CompletedProcess with text output."""
    assert EXE, "the assemplanner console script is not installed"
    full_env = dict(os.environ, COLUMNS="200", **(env or {}))
    return subprocess.run([EXE, *args], cwd=cwd, env=full_env, input=input, capture_output=True, text=True, timeout=timeout)


def cli_json(*args: str, **kw):
    res = cli(*args, "--json", **kw)
    assert res.returncode == 0, res.stderr
    return json.loads(res.stdout)


def write(path: Path, text: str, newline: str = "\n") -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(text.replace("\n", newline).encode("utf-8"))
    return path


def dump_nquads(kb_dir: Path) -> set[str]:
    """Every quad of a local store, as a set of N-Quads lines (to compare store states)."""
    import pyoxigraph as ox

    store_dir = kb_dir / "store"
    if not (store_dir / "CURRENT").exists():
        return set()
    store = ox.Store.read_only(str(store_dir))
    return {str(q) for q in store}
