"""`assemplanner balance PRODUCT|FILE`: balance a line and show stations, loads, tools and metrics.

Thin: reads the problem (a knowledge-base product, or a .json / .IN2 / .alb file), applies
the command-line constraints, calls `assemplanner.balance.solvers.solve` (which checks the
plan), and renders it with rich or as JSON.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

import typer

from assemplanner.cli.common import EndpointOpt, JsonOpt, KbOpt, ModelOpt, console, print_json

FILE_SUFFIXES = (".json", ".in2", ".alb")


def load_problem(target: str, kb: Optional[Path], endpoint: Optional[str]):
    """A Problem from a file path (by suffix or existence) or else a knowledge-base product ID."""
    from assemplanner.balance.formats import read_problem
    from assemplanner.balance.problem import Problem

    path = Path(target)
    if path.suffix.lower() in FILE_SUFFIXES or path.is_file():
        return read_problem(path)
    from assemplanner.cli.common import open_kb

    with open_kb(kb, endpoint) as store:
        product = store.load_product(target)
    return Problem.from_product(product)


def balance(
    target: str = typer.Argument(..., metavar="PRODUCT|FILE", help="A product ID in the knowledge base, or a .json/.IN2/.alb problem file."),
    stations: Optional[int] = typer.Option(None, "--stations", "-m", min=1, help="Number of stations (SALBP-2: fixed; SALBP-1: a maximum)."),
    cycle_time: Optional[float] = typer.Option(None, "--cycle-time", "-c", help="Cycle-time limit in seconds."),
    max_stations: Optional[int] = typer.Option(None, "--max-stations", min=1, help="At most this many stations."),
    objective: Optional[str] = typer.Option(None, "--objective", help="salbp1 (fewest stations) or salbp2 (shortest cycle time). Default: salbp2 if stations are given, else salbp1."),
    solver: str = typer.Option("exact", "--solver", help="exact | heuristic | reflexion"),
    time_limit: float = typer.Option(10.0, "--time-limit", min=0.01, help="Seconds the solver may spend."),
    tie_break: bool = typer.Option(True, "--tie-break/--no-tie-break", help="Break ties by fewest tool changes, then most even loads."),
    json_out: bool = JsonOpt,
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    model: Optional[str] = ModelOpt,
    iterations: int = typer.Option(8, "--iterations", min=1, help="reflexion: the Actor's proposal budget."),
    memory: Optional[Path] = typer.Option(None, "--memory", help="reflexion: long-term memory file (JSON; lessons are kept across runs)."),
    target_value: Optional[float] = typer.Option(None, "--target", help="reflexion: stop at this objective value (default: the proven lower bound)."),
    evaluator: str = typer.Option("metrics", "--evaluator", help="reflexion: metrics or llm (an LLM judges the feedback)."),
) -> None:
    """Balance an assembly line: stations, tasks in order, loads, tools, and the metrics."""
    from assemplanner.balance.solvers import solve
    from assemplanner.cli.common import model_from
    from assemplanner.errors import InputError

    problem = load_problem(target, kb, endpoint)
    changes: dict[str, Any] = {}
    if stations is not None:
        changes["stations"] = stations
    if cycle_time is not None:
        if cycle_time <= 0:
            raise InputError(f"the cycle time must be positive, got {cycle_time:g}", "--cycle-time")
        changes["cycle_time"] = cycle_time
    if max_stations is not None:
        changes["max_stations"] = max_stations
    if changes:
        problem = problem.copy_with(**changes)
    options: dict[str, Any] = {"tie_break": tie_break}
    if solver == "reflexion":
        options.update(model=model_from(model), max_iterations=iterations, memory_path=memory,
                       target=target_value, evaluator=evaluator)
    sol = solve(problem, objective=objective, solver=solver, time_limit=time_limit, **options)
    if json_out:
        data = sol.to_dict()
        data["problem"] = problem.name or target
        print_json(data)
        return
    render(problem, sol, target)


def render(problem, sol, target: str) -> None:
    from rich.table import Table

    out = console()
    ct = sol.cycle_time or 0
    limit = sol.cycle_time_limit
    scale_to = max(ct, limit or 0) or 1
    width = 20
    title = f"{problem.name or target}: {sol.objective.upper()} by {sol.solver}, {sol.status}"
    table = Table(title=title, title_justify="left")
    table.add_column("Station", justify="right")
    table.add_column("Tasks (in order)")
    table.add_column("Load (s)", justify="right")
    table.add_column("Tools")
    table.add_column("Load", no_wrap=True)
    for st in sol.stations:
        filled = int(round(width * st.load / scale_to))
        bar = "█" * filled + " " * (width - filled)
        if limit:
            mark = min(width - 1, int(round(width * limit / scale_to)) - 1)
            if mark >= filled:
                bar = bar[:mark] + "│" + bar[mark + 1:]
        colour = "red" if st.load == ct else "green"
        tasks = ", ".join(st.tasks) or "(empty)"
        table.add_row(str(st.index), tasks, f"{st.load:g}", ", ".join(st.tools) or "-", f"[{colour}]{bar}[/{colour}]")
    out.print(table)
    m = sol.metrics
    lbr = f"{m['LBR'] * 100:.1f}%" if m.get("LBR") is not None else "-"
    bound_unit = " stations" if sol.objective == "salbp1" else " s"
    lb = f"{sol.lower_bound:g}{bound_unit}" if sol.lower_bound is not None else "-"
    gap = f"{sol.gap * 100:.1f}%" if sol.gap is not None else "-"
    metrics = Table(show_header=True, title="Metrics", title_justify="left")
    for col in ("CT", "NWU", "LBR", "TCT", "NITC", "idle", "smoothness", "lower bound", "gap", "time"):
        metrics.add_column(col, justify="right")
    metrics.add_row(
        f"{m['CT']:g} s", str(m["NWU"]), lbr, str(m["TCT"]), str(m["NITC"]), f"{m['idle_time']:g} s",
        f"{m['smoothness_index']:.2f}", lb, gap, f"{sol.time_seconds:.2f} s",
    )
    out.print(metrics)
    if limit:
        out.print(f"│ marks the cycle-time limit, {limit:g} s. Lower bound: {sol.lower_bound_reason or '-'}.")
    if sol.tie_break:
        out.print(f"Tie-breakers (fewest tool changes, then most even loads): {sol.tie_break}.")


def register(app: typer.Typer) -> None:
    app.command("balance")(balance)
