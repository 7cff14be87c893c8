"""`assemplanner bench ...`: the benchmark harnesses (qa, balance, salbp, startup)."""

from __future__ import annotations

import importlib

import typer

bench_app = typer.Typer(help="Benchmarks: the paper's tables and the SALBP sets, measured here.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    # Each harness module adds its commands; one that is not there yet is skipped.
    for name in ("bench_qa", "bench_balance"):
        try:
            module = importlib.import_module(f"assemplanner.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"assemplanner.cli.{name}":
                continue
            raise
        module.register(bench_app)
    app.add_typer(bench_app, name="bench")
