"""`assemplanner bench plan`: the paper's Tables 4 and 5, scored by the plan checker (assemplanner.bench.plan)."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from assemplanner.cli.common import JsonOpt, console, print_json


def register(bench_app: typer.Typer) -> None:
    bench_app.command("plan")(bench_plan)


def bench_plan(
    data: Optional[Path] = typer.Option(None, "--data", help="The paper's data folder (holds QA/data_valve.txt). "
                                        "Default: the packaged copy of benchmarks/data/assemplanner-paper.",
                                        show_default=False),
    policy: str = typer.Option("rules", "--policy", help="rules, or llm (needs --model; recorded replies are replayed "
                               "from $ASSEMPLANNER_LLM_CACHE)."),
    model: Optional[str] = typer.Option(None, "--model", help="litellm model for --policy llm.", show_default=False),
    shots: int = typer.Option(2, "--shots", help="llm policy: worked examples from other products (0, 1, 2)."),
    no_ablations: bool = typer.Option(False, "--no-ablations", help="Only the full agent (skip Table 5)."),
    time_limit: float = typer.Option(10.0, "--time-limit", help="Seconds per balancer call."),
    case: Optional[List[str]] = typer.Option(None, "--case", help="Only these cases (product IDs, prv1, ambiguous, "
                                             "unknown, blocked); repeatable.", show_default=False),
    as_json: bool = JsonOpt,
) -> None:
    """Plan all 38 products of the paper's documents and prv1, check every plan, and score Table 4 / Table 5."""
    from assemplanner.bench.plan import PAPER_TABLE4, run

    con = console(stderr=True)
    with con.status("planning") as status:
        result = run(data, policy=policy, model=model, shots=shots if policy == "llm" else 0,
                     ablations=not no_ablations, time_limit=time_limit, only=case or None, paper_scene=not case,
                     progress=lambda msg: status.update(f"planning {msg}"))
    data_out = result.to_dict()
    if as_json:
        print_json(data_out)
        return
    from rich.table import Table

    pct = lambda x: "-" if x is None else f"{100 * x:.1f}%"  # noqa: E731
    table = Table(title="Table 4 / Table 5: plans scored by `assemplanner check` (micro-averages)", title_justify="left")
    for col in ("policy", "products", "Task", "Subtask", "Location", "Object", "optimal CT", "CT / optimum", "refusals right",
                "median s"):
        table.add_column(col, justify="left" if col == "policy" else "right")
    for r in data_out["table"]:
        table.add_row(r["policy"], str(r["products"]), pct(r["task"]), pct(r["subtask"]), pct(r["location"]),
                      pct(r["object"]), pct(r["optimal"]), "-" if r["ct_over_optimum"] is None else f"{r['ct_over_optimum']:.3f}",
                      f"{r['refusals_right']}/{r['refusals']}", f"{r['median_seconds']:.3f}")
    p = PAPER_TABLE4
    table.add_row(p["policy"], "-", pct(p["task"]), pct(p["subtask"]), pct(p["location"]), pct(p["object"]), "-", "-", "-", "-")
    out = console()
    out.print(table)
    wrong = [c for c in result.cases.get("full", []) if not c.right]
    for c in wrong:
        out.print(f"[red]wrong[/red] {c.name}: expected {c.expect}, got {c.outcome}: {c.detail}", markup=True)
    ps = data_out["paper_scene"]
    if ps.get("plans"):
        lacking = ", ".join(f"{item} ({n})" for item, n in ps["most_lacking"]) or "nothing"
        out.print(f"The paper's own scene graph, imported ({ps['import']['mapped']} names mapped, {ps['import']['ambiguous']} "
                  f"ambiguous, {ps['import']['unmapped']} unmapped): {ps['complete']} of {len(ps['plans'])} valve plans "
                  f"complete; it lacks most often: {lacking}")
    out.print(f"{sum(len(v) for v in result.cases.values())} runs in {result.seconds:.1f} s")
