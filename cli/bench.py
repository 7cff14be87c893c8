"""`assemplanner bench ...`: the benchmark harnesses (qa, balance, salbp, startup)."""

from __future__ import annotations

import typer

from assemplanner.cli.common import register_modules

bench_app = typer.Typer(help="Benchmarks: the paper's tables and the SALBP sets, measured here.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    register_modules(bench_app, ("bench_qa", "bench_balance", "bench_plan"))
    app.add_typer(bench_app, name="bench")
