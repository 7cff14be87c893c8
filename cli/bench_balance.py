"""`assemplanner bench balance` (the paper's Table 3 on the valve) and `bench salbp DIR`."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

import typer

from assemplanner.cli.common import JsonOpt, ModelOpt, console, print_json
from assemplanner.errors import CheckFailed


def bench_balance(
    solver: Optional[list[str]] = typer.Option(None, "--solver", help="Solvers to run (repeatable). Default: exact and heuristic."),
    stations: int = typer.Option(5, "--stations", min=1, help="Number of stations (the paper's valve case: 5)."),
    cycle_time: float = typer.Option(250, "--cycle-time", help="Cycle-time limit in seconds (the paper's valve case: 250)."),
    time_limit: float = typer.Option(10.0, "--time-limit", min=0.01, help="Seconds per solve."),
    data: Optional[Path] = typer.Option(None, "--data", help="Folder with valve_table2.json and valve_dataset_json.json."),
    json_out: bool = JsonOpt,
    model: Optional[str] = ModelOpt,
) -> None:
    """The paper's Table 3 layout (NITC, NWU, CT, TCT, LBR) on the 12-operation valve, paper rows quoted beside ours."""
    from assemplanner.bench.balance import run
    from assemplanner.cli.common import model_from

    solvers = tuple(solver) if solver else ("exact", "heuristic")
    options = {}
    if "reflexion" in solvers:
        options["model"] = model_from(model)
    report = run(solvers, stations=stations, cycle_time=cycle_time, time_limit=time_limit, data_dir=data, **options)
    if json_out:
        print_json(report)
        return
    from rich.table import Table

    out = console()
    table = Table(title=f"Valve case, {stations} stations, CT limit {cycle_time:g} s (paper Table 3 layout)", title_justify="left")
    for col in ("Method", "Precedence", "Status", "NITC", "NWU", "CT (s)", "TCT", "LBR", "Time (s)"):
        table.add_column(col, justify="left" if col in ("Method", "Precedence", "Status") else "right")
    for r in report["rows"]:
        table.add_row(r["method"], r["variant"], r["status"], str(r["NITC"]), str(r["NWU"]), f"{r['CT']:g}", str(r["TCT"]),
                      f"{r['LBR'] * 100:.1f}%", f"{r['time_seconds']:.3f}")
    for r in report["paper"]:
        def f(v, fmt="{}"):
            return "n/s" if v is None else fmt.format(v)
        table.add_row(r["method"], "paper", "quoted", f(r["NITC"]), f(r["NWU"]), f(r["CT"]), f(r["TCT"]),
                      f(r["LBR"] * 100 if r["LBR"] is not None else None, "{:.1f}%"), "")
    out.print(table)
    out.print("n/s: not stated in the paper. table2 = precedence of the paper's Table 2; dataset = the paper's "
              "line_balance_dataset.json. Times exclude the one-off OR-Tools import.")


def bench_salbp(
    folder: Path = typer.Argument(..., metavar="DIR", help="A folder of .IN2 or .alb instances."),
    optima: Optional[Path] = typer.Option(None, "--optima", help="Optimum table (CSV). For .IN2 it also lists each instance's c or m."),
    objective: Optional[str] = typer.Option(None, "--objective", help="salbp1 or salbp2 (picks the default table beside DIR)."),
    time_limit: float = typer.Option(10.0, "--time-limit", min=0.01, help="Seconds per instance."),
    every: int = typer.Option(1, "--every", min=1, help="Run every k-th instance only."),
    offset: int = typer.Option(0, "--offset", min=0, help="Start at this instance (with --every)."),
    limit: Optional[int] = typer.Option(None, "--limit", min=1, help="Run at most this many instances."),
    solver: str = typer.Option("exact", "--solver", help="exact | heuristic | reflexion (the tie-breakers are off: pure SALBP)."),
    out: Optional[Path] = typer.Option(None, "--out", help="Also write the JSON report here (written after every instance)."),
    json_out: bool = JsonOpt,
) -> None:
    """Run a folder of SALBP instances; per instance and in total: status, value, known optimum, matched, time.

    Exits 1 when an instance could not be read or solved, or a claimed optimum contradicts the table."""
    from assemplanner.bench.salbp import load_cases, run_case, summarise

    cases = load_cases(folder, optima, objective)[offset::every]
    if limit is not None:
        cases = cases[:limit]
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    results = []
    err = console(stderr=True)
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=err, transient=json_out) as progress:
        task = progress.add_task("solving", total=len(cases))
        for case in cases:
            progress.update(task, description=f"{case.label[:28]:28}")
            r = run_case(case, time_limit, solver=solver)
            results.append(r)
            progress.advance(task)
            if out is not None:
                _write(out, folder, results, time_limit)
    report = {"folder": str(folder), "summary": summarise(results, time_limit), "results": [r.to_dict() for r in results]}
    if json_out:
        print_json(report)
    else:
        _print_salbp(report, results)
    s = report["summary"]
    if s["errors"] or s["wrong_optimal"]:
        raise CheckFailed(f"{s['errors']} instances could not be read or solved, {s['wrong_optimal']} wrong 'optimal' "
                          "(see the table)")


def _print_salbp(report: dict, results: list) -> None:
    from rich.table import Table

    c = console()
    table = Table(title=f"SALBP benchmark: {report['folder']}", title_justify="left")
    for col in ("Instance", "Status", "Value", "Bound", "Known", "Matched", "Time (s)"):
        table.add_column(col, justify="left" if col in ("Instance", "Status") else "right")
    for r in results:
        known = str(r.known) if r.known is not None else (f"[{r.known_range[0]},{r.known_range[1]}]" if r.known_range else "-")
        matched = "-" if r.matched is None else ("yes" if r.matched else "no")
        if r.wrong:
            matched = "[red]WRONG[/red]"
        table.add_row(r.label, r.status if not r.error else f"error: {r.error}", f"{r.value:g}" if r.value is not None else "-",
                      f"{r.lower_bound:g}" if r.lower_bound is not None else "-", known, matched, f"{r.time_seconds:.2f}")
    c.print(table)
    s = report["summary"]
    c.print(f"{s['instances']} instances, {s['time_limit']:g} s each: {s['optimal']} proven optimal, "
            f"{s['feasible_only']} feasible only, {s['errors']} errors; known optimum matched "
            f"{s['matched_known_optimum']}/{s['with_known_optimum']}; wrong 'optimal': {s['wrong_optimal']}; "
            f"time median {s['time_median']} s, mean {s['time_mean']} s, max {s['time_max']} s; "
            f"{s['solved_within_1s']} proven within 1 s; search engine: {s['search_engine']}.")


def _write(out: Path, folder: Path, results, time_limit: float) -> None:
    from assemplanner.bench.salbp import summarise

    report = {"folder": str(folder), "summary": summarise(results, time_limit), "results": [r.to_dict() for r in results]}
    tmp = Path(str(out) + ".tmp")
    tmp.write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    tmp.replace(out)


def register(bench_app: typer.Typer) -> None:
    bench_app.command("balance")(bench_balance)
    bench_app.command("salbp")(bench_salbp)
