"""Entry point of the `assemplanner` console script.

Sub-apps are registered here; each lives in its own module. Library errors
(`assemplanner.errors`) become one line on stderr and the exit code they carry.
"""

from __future__ import annotations

import os
import sys

import typer

from assemplanner import __version__
from assemplanner.cli.common import register_modules

app = typer.Typer(
    name="assemplanner",
    help="Plan flexible assembly lines from process documents: \"assemplanner plan 'assemble one valve'\" gives a balanced, "
    "checked task list over the knowledge base, the line balancer and the scene graph.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    # Plain help: rich-formatted help imports rich, markdown-it and pydantic (~150 ms per start).
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"assemplanner {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Show the version and exit."),
) -> None:
    """AssemPlanner command line."""


register_modules(app, ("plan", "kb", "qa", "balance", "scene", "skills", "replay", "bench", "report"))


def run() -> None:
    from assemplanner import cli
    from assemplanner.errors import AssemPlannerError

    try:
        app()
    except AssemPlannerError as exc:
        sys.stderr.write(f"error: {exc}\n")
        sys.exit(exc.exit_code)
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        sys.exit(130)
    except SystemExit as exc:
        if not cli.FAST_EXIT:
            raise
        # The command asked to skip the interpreter's teardown (freeing OR-Tools, pandas and a
        # solve's models takes 0.5 s or more): its output is written, its stores are closed.
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
