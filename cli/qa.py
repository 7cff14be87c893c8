"""`assemplanner qa`: grounded questions about assembly processes (the KnowledgeAgent, paper §3.3)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, Optional

import typer

from assemplanner.cli.common import EndpointOpt, JsonOpt, KbOpt, ModelOpt, console, model_from, open_kb, print_json


def register(app: typer.Typer) -> None:
    app.command("qa")(qa)


def qa(
    question: Optional[str] = typer.Argument(None, help="The question, in words.", show_default=False),
    questions: Optional[Path] = typer.Option(
        None, "--questions", help="A JSON list or JSONL file of objects with a \"question\" field.", show_default=False
    ),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Where --questions writes its JSONL answers (default: stdout).", show_default=False),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    model: Optional[str] = ModelOpt,
    embedding_model: Optional[str] = typer.Option(
        None, "--embedding-model", help="litellm embedding model for the retrieval layer (default: hashed n-gram TF-IDF).", show_default=False
    ),
    explain: bool = typer.Option(False, "--explain", help="Also show the retrieval hits, the subgraph and the SPARQL."),
    as_json: bool = JsonOpt,
) -> None:
    """Answer a question from the knowledge base, with the evidence it rests on.

    Exit code 0 when the knowledge base answered, 1 when it could not (the answer says why:
    an unknown product, a question about what no document states, two questions in one),
    2 on bad input (an empty question, an unreadable --questions file).
    """
    from assemplanner.errors import CheckFailed, InputError
    from assemplanner.knowledge.qa import QAEngine

    if (question is None) == (questions is None):
        raise InputError("give either a QUESTION or --questions FILE", "qa")
    if question is not None and not question.strip():
        raise InputError("the question is empty", "QUESTION")
    if out is not None and questions is None:
        raise InputError("--out goes with --questions", "--out")
    items = _read_questions(questions) if questions is not None else None
    with open_kb(kb, endpoint) as store:
        engine = QAEngine(store, model=model_from(model), embedding_model=embedding_model, index_dir=_index_dir(store))
        if items is None:
            answer = engine.ask(question, explain=explain)
            if as_json:
                print_json(answer.to_dict())
            else:
                _render(answer, explain)
            if not answer.answerable:
                raise CheckFailed("the knowledge base does not answer this question (the answer above says why)", "qa")
            return
        lines = []
        unanswered = 0
        for text in items:
            answer = engine.ask(text, explain=explain)
            unanswered += not answer.answerable
            record: dict[str, Any] = {"question": text, "answer": answer.text}
            if as_json or explain:
                record = answer.to_dict()
            lines.append(json.dumps(record, ensure_ascii=False))
    body = "".join(line + "\n" for line in lines)
    if out is None:
        sys.stdout.write(body)
    else:
        try:
            out.write_text(body, encoding="utf-8")
        except OSError as exc:
            raise InputError(f"cannot write the answers: {exc.strerror}", str(out)) from None
        console(stderr=True).print(f"wrote {len(lines)} answers to {out}")
    if unanswered:
        raise CheckFailed(f"{unanswered} of {len(lines)} questions were not answered (\"answerable\": false)", "qa")


def _index_dir(store) -> Optional[Path]:
    """Where the retrieval index lives: beside a local store (`<kb>/store.index`); none for an endpoint."""
    folder = getattr(store, "store_dir", None)
    return Path(folder).with_name(Path(folder).name + ".index") if folder is not None else None


def _read_questions(path: Path) -> list[str]:
    from assemplanner.errors import InputError

    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise InputError(f"cannot read the questions: {exc.strerror}", str(path)) from None
    except UnicodeDecodeError:
        raise InputError("the questions file is not UTF-8 text", str(path)) from None
    stripped = text.lstrip()
    records: list[tuple[int, Any]] = []
    if stripped.startswith("["):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputError(f"not valid JSON: {exc.msg}", f"{path}:{exc.lineno}") from None
        records = [(0, item) for item in data]
    else:
        for n, line in enumerate(text.splitlines(), start=1):
            if not line.strip():
                continue
            try:
                records.append((n, json.loads(line)))
            except json.JSONDecodeError as exc:
                raise InputError(f"not a JSON line: {exc.msg}", f"{path}:{n}") from None
    out = []
    for k, (line, item) in enumerate(records, start=1):
        where = f"{path}:{line}" if line else f"{path} (item {k})"
        if not isinstance(item, dict) or not isinstance(item.get("question"), str):
            raise InputError('each entry must be an object with a "question" string', where)
        if not item["question"].strip():
            raise InputError("the question is empty", where)
        out.append(item["question"])
    return out


def _render(answer, explain: bool) -> None:
    con = console()
    style = "" if answer.answerable else "yellow"
    con.print(answer.text, style=style, markup=False, highlight=False)
    if answer.engine != "embedded" and answer.model:
        con.print(f"(answered by {answer.model} from the retrieved context)", style="dim", markup=False)
    if not explain:
        return
    from rich.panel import Panel
    from rich.syntax import Syntax
    from rich.table import Table

    entities = {k: val for k, val in answer.entities.items()}
    con.print(Panel(json.dumps(entities, indent=2, ensure_ascii=False), title=f"understood: {answer.intent}", title_align="left"))
    if answer.retrieval:
        hits = Table(title="vector layer: top hits", title_justify="left")
        for col in ("score", "kind", "text", "source"):
            hits.add_column(col)
        for h in answer.retrieval.get("hits", []):
            src = f"{h.get('document') or ''}:{h.get('line') or ''}".strip(":")
            hits.add_row(f"{h['score']:.3f}", h["kind"], h["text"][:90], src)
        con.print(hits)
        sub = answer.retrieval.get("subgraph", [])
        if sub:
            graph = Table(title=f"graph layer: one-hop subgraph ({len(sub)} triples)", title_justify="left")
            for col in ("subject", "predicate", "object", "source"):
                graph.add_column(col)
            for t in sub[:40]:
                src = f"{t.get('document') or ''}:{t.get('line') or ''}".strip(":")
                graph.add_row(_short(t["subject"]), t["predicate"], str(t["object"])[:70], src)
            con.print(graph)
    if answer.evidence:
        ev = Table(title="evidence", title_justify="left")
        for col in ("subject", "predicate", "object", "source"):
            ev.add_column(col)
        for e in answer.evidence[:40]:
            src = f"{e.document or ''}:{e.line or ''}".strip(":")
            ev.add_row(_short(e.subject), e.predicate, str(e.object)[:80], src)
        con.print(ev)
    for run in answer.queries:
        con.print(Syntax(run.text(), "sparql", word_wrap=True), f"[dim]{run.rows} rows[/]")
    for note in answer.notes:
        con.print(f"note: {note}", style="dim", markup=False)


def _short(iri: str) -> str:
    from assemplanner.knowledge import vocab as v

    return iri[len(v.ID):] if iri.startswith(v.ID) else iri
