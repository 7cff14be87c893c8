"""Rendering helpers and shared options for every command.

Every command that prints data takes `--json`; errors go to stderr as one line.
rich is imported lazily so that `--help` stays fast.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any, Optional

import typer

JsonOpt = typer.Option(False, "--json", help="Print machine-readable JSON instead of tables.")
KbOpt = typer.Option(
    None,
    "--kb",
    help="Knowledge-base folder (documents + store). Default: $ASSEMPLANNER_KB, else the packaged default.",
    show_default=False,
)
EndpointOpt = typer.Option(
    None,
    "--endpoint",
    help="SPARQL 1.1 server URL to use instead of the embedded store (also $ASSEMPLANNER_ENDPOINT).",
    show_default=False,
)
ModelOpt = typer.Option(
    None,
    "--model",
    help="litellm model string to use an LLM (also $ASSEMPLANNER_MODEL). Default: embedded engine, no model.",
    show_default=False,
)


def register_modules(app: typer.Typer, names: tuple[str, ...]) -> None:
    """Let each `assemplanner.cli.<name>` module add its commands to `app` via its `register(app)`.

    A module that does not exist is skipped, so the tree stays usable while a command group
    is being built; an import error inside an existing module is not hidden.
    """
    import importlib

    for name in names:
        try:
            module = importlib.import_module(f"assemplanner.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"assemplanner.cli.{name}":
                continue
            raise
        module.register(app)


def console(stderr: bool = False):
    from rich.console import Console

    # Errors and notes on stderr are single lines that must not be wrapped mid-path. Output
    # that goes to a file or a pipe is printed at full width: a program reading it has no
    # 80 columns to fit (rich's default when it sees no terminal), and cut cells lose data.
    stream = sys.stderr if stderr else sys.stdout
    width = None
    if not (hasattr(stream, "isatty") and stream.isatty()) and not os.environ.get("COLUMNS"):
        width = 100_000
    return Console(stderr=stderr, highlight=False, soft_wrap=stderr, width=width)


def print_json(data: Any) -> None:
    sys.stdout.write(json.dumps(data, indent=2, ensure_ascii=False, default=_json_default) + "\n")


def _json_default(obj: Any) -> Any:
    if isinstance(obj, Path):
        return str(obj)
    if hasattr(obj, "to_dict"):
        return obj.to_dict()
    if isinstance(obj, (set, frozenset)):
        return sorted(obj)
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def model_from(option: Optional[str]) -> Optional[str]:
    return option or os.environ.get("ASSEMPLANNER_MODEL") or None


def open_kb(kb: Optional[Path], endpoint: Optional[str], write: bool = False):
    """Open the knowledge base the options name (see assemplanner.knowledge.opening.open_knowledge_base)."""
    from assemplanner.knowledge.opening import open_knowledge_base

    return open_knowledge_base(kb_dir=kb, endpoint=endpoint, write=write)
