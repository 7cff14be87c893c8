"""`assemplanner skills map|export|rules`: robot programs from a plan, their Cypher export, the rule table.

Thin: reads the files, calls `assemplanner.skills`, renders with rich or prints JSON / text.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from assemplanner.cli.common import JsonOpt, console, print_json

app = typer.Typer(help="Skill mapping: robot programs from a plan (mapping rules, parameters, Cypher export).",
                  no_args_is_help=True)

SceneOpt = typer.Option(None, "--scene", help="Scene file (Turtle). Default: the plan's scene.source, else the packaged cell.",
                        show_default=False)
RulesOpt = typer.Option(None, "--rules", help="Extra skill_rules.json (or a folder holding one), tried before the packaged "
                        "rules. Default: the plan's knowledge-base folder's skill_rules.json, if it has one.", show_default=False)


def _write(path: Path, text: str) -> None:
    from assemplanner.errors import InputError

    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot write: {exc.strerror or exc}", str(path)) from None


def render_summary(program: dict, out: Optional[Path] = None) -> None:
    from rich.table import Table

    con = console()
    red = program["redundancy"]
    table = Table(title=f"robot program of {program['product']} ({len(program['subtasks'])} subtasks, "
                        f"{len(program['skills'])} skills)")
    for col in ("station", "robot", "subtasks", "before", "after", "tool changes", "end/start", "same pose"):
        table.add_column(col, justify="right" if col not in ("robot",) else "left")
    for st in program["stations"]:
        r = st["redundancy"]
        n_sub = sum(1 for s in program["subtasks"] if s["station"] == st["index"])
        table.add_row(str(st["index"]), str(st.get("robot")), str(n_sub), str(r["before"]), str(r["after"]),
                      str(r["removed"]["tool_change"]), str(r["removed"]["end_start"]), str(r["removed"]["same_pose"]))
    con.print(table)
    con.print(f"{red['after']} instructions; the redundancy removal saved {red['saved']} of {red['before']}"
              + (f"; written to {out}" if out else ""))


def map_cmd(
    plan: Path = typer.Argument(..., metavar="PLAN.json", help="A plan (assemplanner plan ... -o PLAN.json)."),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="Write the program JSON here."),
    text: bool = typer.Option(False, "--text", help="Print the program as a readable robot program."),
    scene: Optional[Path] = SceneOpt,
    rules: Optional[Path] = RulesOpt,
    json_out: bool = JsonOpt,
) -> None:
    """Map a plan's subtasks to robot skills and write one program per workstation."""
    import json

    from assemplanner.skills import map_plan_file, to_text

    program = map_plan_file(plan, scene=scene, rules=rules)
    if output is not None:
        _write(output, json.dumps(program, indent=1, ensure_ascii=False) + "\n")
    if text:
        typer.echo(to_text(program), nl=False)
    elif json_out:
        print_json(program)
    else:
        render_summary(program, output)


def export_cmd(
    source: Optional[Path] = typer.Argument(None, metavar="PROGRAM.json|PLAN.json",
                                            help="A program, or a plan to map first (not needed for --format rules)."),
    fmt: str = typer.Option("cypher", "--format", "-f", help="cypher (the mapped plan as a graph) | rules (the mapping rules)."),
    dialect: str = typer.Option("neo4j", "--dialect", help="neo4j | kuzu (Kùzu and LadybugDB need their tables declared)."),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="Write the script here (default: standard output)."),
    scene: Optional[Path] = SceneOpt,
    rules: Optional[Path] = RulesOpt,
) -> None:
    """Export the mapped plan, or the mapping rules, as a Cypher script."""
    from assemplanner.errors import InputError
    from assemplanner.skills.cypher import DIALECTS, program_cypher, rules_cypher

    if dialect not in DIALECTS:
        raise InputError(f"unknown dialect {dialect!r} (choose {' or '.join(DIALECTS)})", "--dialect")
    if fmt == "cypher":
        if source is None:
            raise InputError("give the PROGRAM.json or PLAN.json to export", "PROGRAM.json")
        from assemplanner.skills import load_mapped

        script = program_cypher(load_mapped(source, scene=scene, rules=rules), dialect)
    elif fmt == "rules":
        from assemplanner.skills import load_rules
        from assemplanner.skills.program import read_json

        extra = rules
        if extra is None and source is not None:
            from assemplanner.skills.program import kb_folder

            extra = kb_folder(read_json(source, "plan or program"))
        script = rules_cypher(load_rules(extra), dialect)
    else:
        raise InputError(f"unknown format {fmt!r} (choose cypher or rules)", "--format")
    if output is None:
        typer.echo(script, nl=False)
    else:
        _write(output, script)


def rules_cmd(
    rules: Optional[Path] = typer.Option(None, "--rules", help="Extra skill_rules.json (or a folder holding one), tried first.",
                                         show_default=False),
    kb: Optional[Path] = typer.Option(None, "--kb", help="A knowledge-base folder whose skill_rules.json to add.", show_default=False),
    json_out: bool = JsonOpt,
) -> None:
    """List the skill-mapping rules (first match wins) and the skills' parameters."""
    from assemplanner.skills import load_rules

    rs = load_rules(rules or kb)
    if json_out:
        print_json(rs.to_dict())
        return
    from rich.table import Table

    con = console()
    table = Table(title="skill-mapping rules (first match wins)")
    from assemplanner.skills.rules import PACKAGED

    own = any(r.source != PACKAGED for r in rs.rules)  # the source column only when a KB adds rules
    for col in ("#", "rule", "when", "skill", "Start / Operation / End", "parameters (default)") + (("source",) if own else ()):
        table.add_column(col)
    for k, r in enumerate(rs.rules, 1):
        skill = rs.skills[r.skill]
        phases = rs.phases(r)

        def ops(items):
            names = []
            for t in items:
                names.append("for each new part: " + (t["do"] if isinstance(t["do"], str) else "…") if "for_each" in t else t["op"])
            return ", ".join(names) or "–"

        when = ", ".join(f"{key}={'|'.join(v) if isinstance(v, list) else v}" for key, v in r.match.items())
        params = ", ".join(f"{n} ({s.get('default') if s.get('default') is not None else ('required' if not s.get('optional') else 'if given')}"
                           f"{' ' + s['unit'] if s.get('unit') and s.get('default') is not None else ''})"
                           for n, s in rs.param_specs(r).items())
        table.add_row(str(k), r.id, when, f"{r.skill} ({skill.label})",
                      f"{ops(phases['start'])} / {ops(phases['operation'])} / {ops(phases['end'])}", params or "–",
                      *((("packaged" if r.source == PACKAGED else r.source),) if own else ()))
    con.print(table)


def register(root: typer.Typer) -> None:
    app.command("map")(map_cmd)
    app.command("export")(export_cmd)
    app.command("rules")(rules_cmd)
    root.add_typer(app, name="skills")
