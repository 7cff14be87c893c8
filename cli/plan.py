"""`assemplanner plan` and `assemplanner check`: SchedAgent and the plan validator."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Optional

import typer

from assemplanner.cli.common import EndpointOpt, JsonOpt, KbOpt, ModelOpt, console, open_kb, print_json
from assemplanner.errors import CheckFailed, InputError

SceneOpt = typer.Option(None, "--scene", help="Scene graph (Turtle). Default: $ASSEMPLANNER_SCENE, the KB folder's "
                        "scenes/*.ttl, else the packaged valve cell.", show_default=False)


def plan(
    instruction: str = typer.Argument(..., help='What to assemble, e.g. "assemble one valve", "20 units of cm1 on 4 stations".'),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    scene: Optional[Path] = SceneOpt,
    policy: str = typer.Option("rules", "--policy", help="rules (offline, default) or llm (needs --model)."),
    model: Optional[str] = ModelOpt,
    shots: int = typer.Option(0, "--shots", help="llm policy: worked examples from other products of the KB (0, 1 or 2)."),
    stations: Optional[int] = typer.Option(None, "--stations", help="Stations to balance over (overrides the words)."),
    cycle_time: Optional[float] = typer.Option(None, "--cycle-time", help="Cycle-time limit in seconds (overrides the words)."),
    quantity: Optional[int] = typer.Option(None, "--quantity", help="Units to build (overrides the words)."),
    time_limit: float = typer.Option(10.0, "--time-limit", help="Seconds the line balancer may take per call."),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="Write the plan JSON to this file."),
    trace: Optional[Path] = typer.Option(None, "--trace", help="Write the agent's trace (JSON lines) to this file."),
    replay_trace: Optional[Path] = typer.Option(None, "--replay-trace", help="Reproduce a plan from a recorded trace, offline."),
    markdown: bool = typer.Option(False, "--markdown", help="Print a work instruction in Markdown."),
    program: Optional[Path] = typer.Option(None, "--program", help="Also map the plan to robot programs and write them "
                                           "here (the JSON of `skills map`)."),
    html: Optional[Path] = typer.Option(None, "--html", help="Also write the plan's HTML report (`assemplanner report`) to this file."),
    json_out: bool = JsonOpt,
) -> None:
    """Plan an instruction: a balanced, resource-complete task list, checked before it is shown.

    Exit 0 for a complete, valid plan; 1 for a blocked or invalid one; 2 for bad input
    (an unknown or ambiguous product, a bad option).
    """
    import math

    from assemplanner.plan.agent import Request
    from assemplanner.plan.planner import make_plan
    from assemplanner.scene import load_scene

    if cycle_time is not None and not (math.isfinite(cycle_time) and cycle_time > 0):
        raise InputError(f"the cycle time must be a positive number of seconds, got {cycle_time}", "--cycle-time")
    if stations is not None and stations < 1:
        raise InputError(f"--stations must be 1 or more, got {stations}", "--stations")
    if quantity is not None and quantity < 1:
        raise InputError(f"--quantity must be 1 or more, got {quantity}", "--quantity")
    if not (math.isfinite(time_limit) and time_limit > 0):
        raise InputError(f"--time-limit must be a positive number of seconds, got {time_limit}", "--time-limit")
    for path, option in ((output, "--output"), (trace, "--trace")):
        if path is not None:
            _writable(path, option)
    if kb is not None and not Path(kb).is_dir():
        raise InputError("no such knowledge-base folder", "--kb")
    the_scene = load_scene(scene, kb)
    with open_kb(kb, endpoint) as base:
        outcome = make_plan(Request(instruction, stations, cycle_time, quantity), base, the_scene, policy=policy,
                            model=model, shots=shots, kb_dir=kb, time_limit=time_limit, trace_path=trace,
                            replay_trace=replay_trace)
    result = outcome.plan
    if output is not None:
        _write_json(output, result)
    if program is not None and result["status"] == "complete" and result["check"]["valid"]:
        from assemplanner.skills import load_rules, map_plan

        _write_json(program, map_plan(result, the_scene, load_rules(kb), where=str(output) if output else None))
    if html is not None:  # a blocked plan gets its page too: it shows what is missing
        from assemplanner.report import build_report

        wrote_program = program is not None and result["status"] == "complete" and result["check"]["valid"]
        build_report(output, html, plan=result, kb_dir=kb, scene_file=the_scene.source or None,
                     program_path=program if wrote_program else None)
    if json_out:
        print_json(result)
    elif markdown:
        from assemplanner.plan.render import markdown as md

        typer.echo(md(result))
    else:
        render(result)
    if result["status"] != "complete":
        raise CheckFailed(f"the plan is blocked: {_why(result)}")
    if not result["check"]["valid"]:
        raise CheckFailed(f"the plan fails its check: {result['check']['violations'][0]['message']}")


def check(
    plan_file: Path = typer.Argument(..., help="The plan JSON to validate (ours, or one an LLM wrote)."),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    scene: Optional[Path] = SceneOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Validate a plan against the knowledge base and the scene; name every violation by subtask id.

    Exit 0 valid, 1 invalid, 2 unreadable.
    """
    from assemplanner.plan.checker import check_plan, read_plan
    from assemplanner.scene import load_scene

    try:
        data = Path(plan_file).read_bytes()
    except FileNotFoundError:
        raise InputError("no such plan file", str(plan_file)) from None
    except (IsADirectoryError, PermissionError) as exc:
        raise InputError(f"cannot read the plan ({exc.strerror})", str(plan_file)) from None
    the_plan = read_plan(data, str(plan_file))
    if scene is None:
        named = (the_plan.get("scene") or {}).get("source") if isinstance(the_plan.get("scene"), dict) else None
        if named and Path(named).is_file():
            scene = Path(named)
    the_scene = load_scene(scene, kb)
    with open_kb(kb, endpoint) as base:
        product = _product(base, the_plan["product"], str(plan_file))
        report = check_plan(the_plan, product, the_scene)
    report = {"plan": str(plan_file), "product": product.id, "scene": the_scene.name, **report}
    if json_out:
        print_json(report)
    else:
        out = console()
        verdict = "[green]valid[/green]" if report["valid"] else f"[red]invalid[/red] ({len(report['violations'])} violations)"
        out.print(f"{plan_file}: {verdict}")
        out.print(f"Task {'1' if report['task'] else '0'}  Subtask {report['subtask']:.2%}  "
                  f"Location {report['location']:.2%}  Object {report['object']:.2%}")
        for v in report["violations"]:
            where = v["subtask"] or (f"station {v['station']}" if v.get("station") else f"step {v.get('step')}")
            out.print(f"  {where}: [{v['category']}] {v['message']}", markup=False)
    if not report["valid"]:
        raise typer.Exit(1)


def _product(kb: Any, product_id: str, where: str):
    known = {p["id"].lower(): p["id"] for p in kb.products()}
    pid = known.get(product_id.strip().lower())
    if pid is None:
        raise InputError(f"the plan is for product {product_id!r}, which the knowledge base does not have", where)
    return kb.load_product(pid)


def _why(result: dict[str, Any]) -> str:
    parts = [f"the scene lacks {m['kind']} {m['item']} (steps {', '.join(map(str, m['steps']))})" for m in result["missing"]]
    parts += list(result["conflicts"])
    return "; ".join(parts) or "no allocation"


def _writable(path: Path, option: str) -> None:
    """Refuse an output path that cannot be written before any work is done."""
    import os

    parent = Path(path).parent if str(Path(path).parent) else Path(".")
    if Path(path).is_dir():
        raise InputError(f"{path} is a folder; give a file name", option)
    if not parent.is_dir():
        raise InputError(f"the folder {parent} does not exist", option)
    if not os.access(parent, os.W_OK):
        raise InputError(f"the folder {parent} is not writable", option)


def _write_json(path: Path, data: Any) -> None:
    import os
    import tempfile

    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=str(path.parent) if str(path.parent) else ".", prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(data, fh, indent=2, ensure_ascii=False)
            fh.write("\n")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def render(result: dict[str, Any]) -> None:
    out = console()
    ct = result["cycle_time"] or 0
    status = "[green]complete[/green]" if result["status"] == "complete" else "[red]blocked[/red]"
    opt = "proven optimal" if result["optimal"] else (f"lower bound {result['lower_bound']:g} s" if result["lower_bound"] else "not proven optimal")
    timing = f"cycle time {ct:g} s, {opt}" if result["cycle_time"] is not None else "no cycle time"
    out.print(f"[bold]{result['product']}[/bold] ({result['product_kind']}) x {result['quantity']}: {status}, "
              f"{timing}; {len(result['stations'])} stations, {len(result['subtasks'])} subtasks")
    if result["stations"]:
        _print_tables(out, result, ct)
    for m in result["missing"]:
        out.print(f"[red]missing[/red] {m['kind']} {m['item']} (steps {', '.join(map(str, m['steps']))}): {m['reason']}")
    for c in result["conflicts"]:
        out.print(f"[yellow]conflict[/yellow] {c}")
    for a in result["assumptions"]:
        out.print(f"assumption: {a}")
    if result["quantity"] > 1 and result.get("total_time") is not None:
        out.print(f"{result['quantity']} units: {result['total_time']:g} s (first unit {result['flow_time']:g} s, then one "
                  f"every {ct:g} s)")
    chk = result["check"]
    if not result["stations"]:
        out.print("check: nothing to execute (the plan is blocked)")
        return
    out.print(f"check: {'valid' if chk['valid'] else 'INVALID'} (Task {int(chk['task'])}, Subtask {chk['subtask']:.0%}, "
              f"Location {chk['location']:.0%}, Object {chk['object']:.0%})")


def _print_tables(out: Any, result: dict[str, Any], ct: float) -> None:
    from rich.table import Table

    width = 24
    table = Table(title="Station allocation", title_justify="left")
    for col, just in (("Station", "right"), ("Steps (in order)", "left"), ("Load (s)", "right"), ("Tools", "left"),
                      ("Load vs cycle time", "left")):
        table.add_column(col, justify=just)  # type: ignore[arg-type]
    for st in result["stations"]:
        filled = int(round(width * st["load"] / ct)) if ct else 0
        bar = "█" * filled + "·" * (width - filled)
        table.add_row(str(st["index"]), ", ".join(map(str, st["steps"])), f"{st['load']:g}", ", ".join(st["tools"]) or "-", bar)
    out.print(table)
    sub = Table(title="Subtasks (one cycle)", title_justify="left")
    for col in ("id", "st.", "action", "item", "where", "step"):
        sub.add_column(col, justify="right" if col in ("st.", "step") else "left")
    operations = {st["index"]: st["operation"] for st in result["steps"]}
    for s in result["subtasks"]:
        item = s.get("item") or (operations.get(s.get("step"), "-") if s["action"] == "process" else "-")
        sub.add_row(s["id"], str(s["station"]), s["action"], str(item), _where(s), str(s.get("step") or ""))
    out.print(sub)


def _where(s: dict[str, Any]) -> str:
    """Where a subtask happens, in a few words: the shelf of a pick, the target of a place."""
    src, to = s.get("from") or {}, s.get("to") or {}
    target = str(to.get("target", "")).replace("_", " ")
    if s["action"] == "pick":
        return f"{src.get('shelf')}, {src.get('room')}"
    if s["action"] == "transfer":
        return f"ws {src.get('station')} -> ws {to.get('station')} {target}".rstrip()
    return f"ws {to.get('station')} {target}".rstrip()


def register(app: typer.Typer) -> None:
    app.command("plan")(plan)
    app.command("check")(check)
