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
    time_limit: float = typer.Option(10.0, "--time-limit", min=0.01, help="Seconds the whole command may take (reading, solving, tie-breakers, checks)."),
    tie_break: bool = typer.Option(True, "--tie-break/--no-tie-break", help="Break ties by fewest tool changes, then most even loads."),
    tie_break_time: float = typer.Option(1.0, "--tie-break-time", min=0.0, help="exact: seconds of the time limit kept for the tie-breakers (at most a quarter of it)."),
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
    import math
    import time

    from assemplanner.balance.solvers import solve
    from assemplanner.cli import STARTED
    from assemplanner.cli.common import model_from
    from assemplanner.errors import InputError

    for option, value in (("--cycle-time", cycle_time), ("--time-limit", time_limit), ("--tie-break-time", tie_break_time),
                          ("--target", target_value)):
        if value is not None and not math.isfinite(value):
            raise InputError(f"expected a finite number of seconds, got {value}", option)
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
    options: dict[str, Any] = {"tie_break": tie_break, "tie_break_time": tie_break_time}
    if solver == "reflexion":
        options.update(model=model_from(model), max_iterations=iterations, memory_path=memory,
                       target=target_value, evaluator=evaluator)
    # The limit is the whole command's: what start-up and reading took is gone, and printing
    # the plan needs a moment after the solver (about 0.2 ms a station as a table).
    left = time_limit - (time.monotonic() - STARTED) - (0.01 + (0.0 if json_out else 2e-4 * problem.n))
    with progress_display(json_out) as progress:
        sol = solve(problem, objective=objective, solver=solver, time_limit=max(0.01, left), progress=progress, **options)
    if solver in ("exact", "heuristic"):
        import assemplanner.cli

        assemplanner.cli.FAST_EXIT = True  # the time limit includes the exit: skip the teardown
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
        spent = f", {sol.tie_break_seconds:.2f} s of the {sol.time_seconds:.2f} s" if sol.tie_break_seconds is not None else ""
        out.print(f"Tie-breakers (fewest tool changes, then most even loads): {sol.tie_break}{spent}.")


class _ProgressLine:
    """The line a long solve shows on a terminal: stage, best value, bound, elapsed time.
    Elapsed is computed when rich redraws (4 times a second), so it moves during a long
    check too; nothing shows for the first second."""

    def __init__(self) -> None:
        from assemplanner.cli import STARTED

        self.started = STARTED
        self.last = None

    def update(self, p) -> None:
        self.last = p

    def __rich__(self):
        import time

        from rich.text import Text

        elapsed = time.monotonic() - self.started
        if elapsed < 1.0:
            return Text("")
        p = self.last
        if p is None:
            return Text(f"balancing ... {elapsed:.1f} s", style="dim")
        unit = f" {p.unit}" if p.unit != "s" else " s"
        best = f"{p.best:g}{unit}" if p.best is not None else "none yet"
        bound = f"{p.bound:g}{unit}" if p.bound is not None else "-"
        return Text(f"{p.stage}: best {best}, bound {bound}, {p.iterations} checks, {elapsed:.1f} s", style="dim")


class progress_display:
    """A context manager giving the solver's `progress` callback: a live line on stderr when
    stderr is a terminal (and the plan does not go to it as JSON for a program), else None."""

    def __init__(self, json_out: bool) -> None:
        import sys

        self.enabled = sys.stderr.isatty()
        self.live = None

    def __enter__(self):
        if not self.enabled:
            return None
        from rich.live import Live

        from assemplanner.cli.common import console

        line = _ProgressLine()
        self.live = Live(line, console=console(stderr=True), transient=True, refresh_per_second=4)
        self.live.__enter__()
        return line.update

    def __exit__(self, *exc) -> None:
        if self.live is not None:
            self.live.__exit__(*exc)


def register(app: typer.Typer) -> None:
    app.command("balance")(balance)
