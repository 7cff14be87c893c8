"""`assemplanner bench qa`: the paper's Table 1 on its 559 connector questions (assemplanner.bench.qa)."""

from __future__ import annotations

import time
from pathlib import Path
from typing import List, Optional

import typer

from assemplanner.cli.common import JsonOpt, console, print_json


def register(bench_app: typer.Typer) -> None:
    bench_app.command("qa")(bench_qa)


def bench_qa(
    gold: Optional[Path] = typer.Option(
        None, "--gold", help="Structured gold JSONL (default: the vendored benchmarks/data copy).", show_default=False
    ),
    documents: Optional[List[Path]] = typer.Option(
        None, "--document", help="Process document(s) to ingest (default: the paper's data_connector.txt).", show_default=False
    ),
    failures: int = typer.Option(10, "--failures", help="How many wrong answers to list.", min=0),
    model: Optional[str] = typer.Option(
        None, "--model", help="Score the LLM path with this litellm model (only when given: $ASSEMPLANNER_MODEL is ignored here, "
        "so the default figures are always the embedded engine's).", show_default=False
    ),
    sets: Optional[List[Path]] = typer.Option(
        None, "--set", help="Score a held-out set instead (a folder with docs/ and questions.jsonl; "
        "e.g. benchmarks/data/qa-heldout/dev). Repeatable.", show_default=False
    ),
    as_json: bool = JsonOpt,
) -> None:
    """Score the embedded KnowledgeAgent by the gold rules: accuracy per question type, SHA, MHA, PTWA, latency."""
    from assemplanner.bench.qa import run

    if sets:
        return _bench_sets(sets, failures, as_json)

    started = time.perf_counter()
    result = run(gold_path=gold, documents=documents or None, model=model, started=started)
    data = result.to_dict()
    if as_json:
        print_json(data)
        return
    from rich.table import Table

    engine = f"LLM path, {model}" if model else "embedded engine, no model"
    table = Table(title=f"Table 1: KnowledgeAgent accuracy ({engine})", title_justify="left")
    for col in ("N", "question type", "questions", "scored", "correct", "accuracy"):
        table.add_column(col, justify="left" if col == "question type" else "right")
    for t in data["types"]:
        acc = "-" if t["accuracy"] is None else f"{100 * t['accuracy']:.1f}%"
        table.add_row(str(t["qtype"]), t["type"], str(t["questions"]), str(t["scored"]), str(t["correct"]), acc)
    con = console()
    con.print(table)
    pct = lambda x: "-" if x is None else f"{100 * x:.1f}%"  # noqa: E731
    lat = data["latency_ms"]
    con.print(
        f"SHA (types 4, 6) {pct(data['SHA'])}   MHA (types 1, 2, 3, 5) {pct(data['MHA'])}   "
        f"PTWA (0.5/0.5) {pct(data['PTWA'])}"
    )
    con.print(
        f"{data['questions']} questions, {data['scored']} scored; latency median {lat['median']:.2f} ms, "
        f"p95 {lat['p95']:.2f} ms; set-up {data['setup_s']:.2f} s, total {data['total_s']:.2f} s"
    )
    for f in data["failures"][:failures]:
        con.print(f"[red]wrong[/] (type {f['qtype']}) {f['question']}\n   -> {f['answer']}", highlight=False)


def _bench_sets(sets: List[Path], failures: int, as_json: bool) -> None:
    from rich.table import Table

    from assemplanner.bench.qa import run_set

    results = [run_set(path).to_dict() for path in sets]
    if as_json:
        print_json(results[0] if len(results) == 1 else results)
        return
    con = console()
    for data in results:
        table = Table(title=f"held-out set {data['set']}: embedded engine, no model", title_justify="left")
        for col in ("category", "questions", "correct", "wrong", "missed"):
            table.add_column(col, justify="left" if col == "category" else "right")
        for cat, c in data["categories"].items():
            table.add_row(cat, str(c["questions"]), str(c["correct"]), str(c["wrong"]), str(c["missed"]))
        con.print(table)
        con.print(
            f"{data['correct']}/{data['questions']} correct ({100 * data['accuracy']:.1f}%), "
            f"{data['wrong']} wrong (answered, but not what was asked), {data['missed']} missed (said it cannot answer)"
        )
        for f in data["failures"][:failures]:
            con.print(f"[red]{f['verdict']}[/] ({f['category']}) {f['question']}\n   -> {f['answer']}", highlight=False)
