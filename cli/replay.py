"""`assemplanner replay PROGRAM.json|PLAN.json`: run robot programs in pybullet and check every instruction.

Thin: reads the file (assemplanner.sim.load_input), runs the replay (assemplanner.sim), renders
the verdicts with rich or as JSON, writes `--report`, and exits 1 naming the first failed
instruction and check.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from assemplanner.cli.common import JsonOpt, console, print_json


def replay(
    source: Path = typer.Argument(..., metavar="PROGRAM.json|PLAN.json",
                                  help="Robot programs (`skills map -o`), or a plan (`plan --json`) to map first."),
    scene: Optional[Path] = typer.Option(None, "--scene", help="Scene graph (Turtle). Default: the plan's scene, else $ASSEMPLANNER_SCENE, else the packaged valve cell."),
    report: Optional[Path] = typer.Option(None, "--report", help="Write the verdicts as JSON to this file."),
    frames: Optional[Path] = typer.Option(None, "--frames", help="Write a PNG snapshot at each subtask into this folder."),
    gif: Optional[Path] = typer.Option(None, "--gif", help="Write an animated GIF of the run (one picture per subtask)."),
    gui: bool = typer.Option(False, "--gui", help="Open the pybullet window (needs a display)."),
    size: str = typer.Option("480x360", "--size", help="Frame size WIDTHxHEIGHT for --frames and --gif."),
    all_rows: bool = typer.Option(False, "--all", help="List every instruction, not only the failed ones."),
    mapping: str = typer.Option("skills", "--mapping", help="How a PLAN.json becomes programs: skills (the skills library, `skills map`) or direct (the replay's own minimal reading of the subtasks)."),
    json_out: bool = JsonOpt,
) -> None:
    """Replay robot programs in a physics simulation (pybullet, headless) and check each instruction."""
    from assemplanner.errors import CheckFailed, InputError
    from assemplanner.sim import Options, replay_file

    try:
        w, h = (int(x) for x in size.lower().split("x"))
        if not (16 <= w <= 4096 and 16 <= h <= 4096):
            raise ValueError
    except ValueError:
        raise InputError(f"--size must be WIDTHxHEIGHT between 16 and 4096, got {size!r}", "--size") from None
    if mapping not in ("skills", "direct"):
        raise InputError(f"--mapping must be skills or direct, got {mapping!r}", "--mapping")
    if not source.is_file():
        raise InputError(f"no such file: {source}", str(source))
    scene_obj = None
    if scene is not None:
        from assemplanner.scene import load_scene

        scene_obj = load_scene(scene)
    options = Options(frames=frames, gif=gif, gui=gui, frame_size=(w, h))
    result = replay_file(source, scene_obj, options, mapping=mapping)
    data = result.to_dict()
    if report is not None:
        import json

        try:
            report.parent.mkdir(parents=True, exist_ok=True)
            report.write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        except OSError as exc:
            raise InputError(f"cannot write the report: {exc.strerror}", "--report") from exc
    if json_out:
        print_json(data)
    else:
        _render(data, all_rows)
    failure = result.first_failure()
    if failure is not None:
        v, c = failure
        what = f"instruction {v.id}" if v.op not in ("carry", "transfer", "station") else v.id
        sub = f", subtask {v.subtask}" if v.subtask else ""
        raise CheckFailed(f"{what} (workstation {v.station}, {v.op}{sub}) failed the {c.name} check: {c.detail}",
                          str(source))


def _render(d: dict, all_rows: bool) -> None:
    from rich.markup import escape
    from rich.table import Table

    out = console()
    st = Table(title=f"Replay of {escape(d['product'] or d['source'])} in {escape(d['scene'])}"
                     + (f" (plan mapped: {d['mapping']})" if d["mapping"] else ""))
    for col in ("station", "robot", "instructions", "passed", "failed", "skipped", "sim time (s)", "planned load (s)", "verdict"):
        st.add_column(col, justify="right" if col not in ("robot", "verdict") else "left")
    for s in d["stations"]:
        colour = "green" if s["status"] == "pass" else "red"
        st.add_row(str(s["index"]), escape(s["robot"] or "-"), str(s["instructions"]), str(s["passed"]), str(s["failed"]),
                   str(s["skipped"]), f"{s['sim_time']:.1f}", "-" if s["load"] is None else f"{s['load']:g}",
                   f"[{colour}]{s['status']}[/]")
    out.print(st)
    rows = [v for v in d["setup"] + d["instructions"] if all_rows or v["status"] == "fail"]
    if rows:
        t = Table(title="Instructions" if all_rows else "Failed")
        for col in ("id", "station", "op", "subtask", "object", "verdict", "checks"):
            t.add_column(col)
        for v in rows:
            checks = "; ".join(f"{c['name']}: {c['detail']}" for c in v["checks"] if all_rows or not c["passed"])
            colour = {"pass": "green", "fail": "red"}.get(v["status"], "dim")
            t.add_row(escape(v["id"]), str(v["station"]), v["op"], escape(v["subtask"] or "-"), escape(v["object"] or "-"),
                      f"[{colour}]{v['status']}[/]", escape(checks))
        out.print(t)
    c = d["counts"]
    verdict = "[green]every check passed[/]" if d["passed"] else "[red]FAILED[/]"
    out.print(f"{c['instructions']} instructions ({c['passed']} passed, {c['failed']} failed, {c['skipped']} skipped), "
              f"{c['carrier_moves']} carrier moves; simulated {d['sim_time']:.1f} s in {d['wall_time']:.1f} s "
              f"(real-time factor {d['real_time_factor']:.0f}): {verdict}")
    for note in d["notes"]:
        out.print(f"note: {escape(note)}")
    if d["frames"]:
        out.print(f"{len(d['frames'])} frames in {escape(str(Path(d['frames'][0]).parent))}")
    if d["gif"]:
        out.print(f"animation: {escape(d['gif'])}")


def register(app: typer.Typer) -> None:
    app.command("replay")(replay)
