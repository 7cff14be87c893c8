"""`assemplanner report PLAN.json`: write the plan's self-contained HTML page.

Thin: calls `assemplanner.report.build_report` and says what it wrote (one line, or `--json`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from assemplanner.cli.common import JsonOpt, print_json


def register(app: typer.Typer) -> None:
    app.command("report")(report)


def report(
    plan: Path = typer.Argument(..., metavar="PLAN.json", help="A plan written by `assemplanner plan --json` (docs/plan-format.md)."),
    output: Optional[Path] = typer.Option(None, "--output", "-o", help="The HTML file to write (default: PLAN with .html).", show_default=False),
    program: Optional[Path] = typer.Option(None, "--program", help="Robot programs from `skills map` (PROGRAM.json) to show.", show_default=False),
    replay: Optional[Path] = typer.Option(None, "--replay", help="A replay report (`replay --report REPORT.json`): verdicts and frames.", show_default=False),
    scene: Optional[Path] = typer.Option(None, "--scene", help="Scene file to draw (default: the one the plan names).", show_default=False),
    kb: Optional[Path] = typer.Option(None, "--kb", help="Folder of the source documents the steps cite (default: the plan's kb, then the packaged one).", show_default=False),
    as_json: bool = JsonOpt,
) -> None:
    """Write one static HTML page of a plan: steps, precedence graph, balance, Gantt, subtasks, scene."""
    from assemplanner.report import build_report

    out = output if output is not None else plan.with_suffix(".html")
    result = build_report(plan, out, program_path=program, replay_path=replay, scene_file=scene, kb_dir=kb)
    if as_json:
        print_json(result.to_dict())
        return
    typer.echo(f"wrote {result.output} ({result.bytes / 1024:.0f} KB): {result.steps} steps, {result.stations} stations, "
               f"{result.subtasks} subtasks, status {result.status or '?'}")
    for note in result.notes:
        typer.echo(f"note: {note}", err=True)
