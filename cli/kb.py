"""`assemplanner kb ...`: ingest, list, show, query, export, remove, validate, stats."""

from __future__ import annotations

import csv
import io
import os
import sys
import tempfile
from pathlib import Path
from typing import List, Optional

import typer

from assemplanner.cli.common import EndpointOpt, JsonOpt, KbOpt, ModelOpt, console, model_from, open_kb, print_json

kb_app = typer.Typer(help="The knowledge base: process documents as an RDF graph you can query.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(kb_app, name="kb")


@kb_app.command("ingest")
def ingest(
    paths: List[Path] = typer.Argument(..., help="Process documents or folders of them.", show_default=False),
    fmt: str = typer.Option("auto", "--format", "-f", help="auto, numbered, prose, markdown, table, xlsx, docx, pdf, json, yaml or rdf."),
    extractor: str = typer.Option("rules", "--extractor", help="rules (the readers) or llm (free-form text, needs --model)."),
    model: Optional[str] = ModelOpt,
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Read documents into the knowledge base; each document is all-or-nothing."""
    from assemplanner.errors import InputError
    from assemplanner.knowledge.ingest import expand_paths, ingest_paths
    from assemplanner.knowledge.readers import FORMATS

    if fmt not in FORMATS:
        raise InputError(f"unknown format {fmt!r} (expected one of {', '.join(FORMATS)})", "--format")
    files = expand_paths(paths)
    if not files:
        raise InputError("no process documents found", " ".join(str(p) for p in paths))
    client = None
    if extractor == "llm":
        from assemplanner.llm import client_from_env

        client = client_from_env(model_from(model))
    with open_kb(kb, endpoint, write=True) as store:
        results = _with_progress(files, lambda tick: ingest_paths(store, files, fmt, extractor, client, tick), as_json)
    failed = [r for r in results if r.status == "failed"]
    if as_json:
        print_json({"location": store.location, "results": [r.to_dict() for r in results], "failed": len(failed)})
    else:
        from rich.table import Table

        table = Table(title=f"Ingest into {store.location}", title_justify="left")
        for col in ("document", "status", "reader", "products", "steps", "triples"):
            table.add_column(col, justify="right" if col in ("steps", "triples") else "left")
        style = {"added": "green", "replaced": "yellow", "unchanged": "dim", "failed": "bold red"}
        for r in results:
            products = ", ".join(r.products[:6]) + (f" +{len(r.products) - 6}" if len(r.products) > 6 else "")
            table.add_row(r.name, f"[{style[r.status]}]{r.status}[/]", r.reader, products, str(r.steps or ""), str(r.triples or ""))
        console().print(table)
        from rich.markup import escape

        err = console(stderr=True)
        for r in results:
            for w in r.warnings:
                err.print(f"[yellow]warning:[/] {escape(w)}", markup=True, highlight=False)
        for r in failed:
            err.print(f"[red]error:[/] {r.error}", markup=True, highlight=False)
    if failed:
        raise typer.Exit(2)


def _with_progress(files, work, quiet: bool):
    """Run `work(tick)` with a progress bar on stderr when there are several files."""
    if quiet or len(files) < 3 or not sys.stderr.isatty():
        return work(None)
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), console=console(stderr=True), transient=True) as bar:
        task = bar.add_task("ingesting", total=len(files))
        seen = []

        def tick(path):
            if seen:
                bar.advance(task)
            seen.append(path)
            bar.update(task, description=f"ingesting {path.name}")

        out = work(tick)
        bar.advance(task)
        return out


@kb_app.command("list")
def list_(kb: Optional[Path] = KbOpt, endpoint: Optional[str] = EndpointOpt, as_json: bool = JsonOpt) -> None:
    """The documents and products in the knowledge base."""
    with open_kb(kb, endpoint) as store:
        docs = store.documents()
        products = store.products()
    if as_json:
        print_json({"location": store.location, "documents": [d.to_dict() for d in docs], "products": products})
        return
    from rich.table import Table

    table = Table(title=f"Knowledge base {store.location}", title_justify="left")
    for col in ("document", "reader", "triples", "products"):
        table.add_column(col, justify="right" if col == "triples" else "left", overflow="fold")
    for d in docs:
        mine = [p for p in products if p["document"] == d.name]
        listed = ", ".join(f"{p['id']} ({p['steps']})" for p in mine)
        table.add_row(d.name, d.reader, str(d.triples), listed or "-")
    console().print(table)
    console().print(f"{len(docs)} documents, {len(products)} products. Steps per product in brackets.")


@kb_app.command("show")
def show(
    product: str = typer.Argument(..., help="Product ID, e.g. prv1 or cm1.", show_default=False),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """A product's assembly process: steps, times, tools, and parts with their roles."""
    from assemplanner.knowledge.model import ROLE_LABELS

    with open_kb(kb, endpoint) as store:
        p = store.load_product(product)
    if as_json:
        data = p.to_dict()
        data["precedence"] = p.precedence()
        print_json(data)
        return
    from rich.markup import escape
    from rich.tree import Tree

    total = sum(s.duration for s in p.steps if s.duration is not None)
    timed = all(s.duration is not None for s in p.steps)
    head = f"[bold]{escape(p.kind)} {escape(p.id)}[/] — {len(p.steps)} steps"
    if timed:
        head += f", {total:g} s in total"
    if p.steps and not p.explicit_precedence:
        head += " [dim](no predecessors given: the steps run in document order)[/]"
    tree = Tree(head)
    # The effective order, as --json's `precedence` gives it: the explicit graph, else the document-order chain.
    after: dict[int, list[int]] = {}
    for before, step in p.precedence():
        after.setdefault(step, []).append(before)
    for s in p.steps:
        label = f"[bold]{s.index}.[/] "
        if s.op_code:
            label += f"[cyan]{escape(s.op_code)}[/] "
        label += f"[bold]{escape(s.operation)}[/] [dim]({escape(s.op_type)})[/]"
        if s.duration is not None:
            label += f"  {s.duration:g} s"
        label += f"  [dim]after: {', '.join(map(str, sorted(after.get(s.index, [])))) or 'start'}[/]"
        node = tree.add(label)
        if s.description:
            node.add(f"[dim]{escape(s.description)}[/]")
        for t in s.tools:
            node.add(f"tool: {escape(t)}")
        for u in s.parts:
            text = f"{u.quantity:g} × " if u.quantity else ""
            text += escape(u.name)
            if u.part_number:
                text += f" [green]{escape(u.part_number)}[/]"
            if u.role:
                text += f"  [yellow]{ROLE_LABELS[u.role]}[/]"
            node.add(f"part: {text}")
    console().print(tree)


@kb_app.command("query")
def query(
    sparql: str = typer.Argument(..., help="A SPARQL query, or @file.rq to read it from a file.", show_default=False),
    out_format: Optional[str] = typer.Option(
        None, "--format", "-f", help="table (the default), json (W3C SPARQL results JSON; --json is the same) or csv.",
        show_default=False),
    allow_service: bool = typer.Option(
        False, "--allow-service", help="Let SERVICE clauses reach other servers (the embedded store refuses them otherwise)."
    ),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Run a SPARQL query (no updates). The default graph is the union of all documents' graphs (embedded store)."""
    from assemplanner.errors import InputError
    from assemplanner.knowledge import vocab
    from assemplanner.knowledge.userquery import refuse_update, undeclared_prefix

    if sparql.startswith("@"):
        path = Path(sparql[1:])
        try:
            sparql = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(f"cannot read the query file: {exc}", str(path)) from None
    if out_format is not None and out_format not in ("table", "json", "csv"):
        raise InputError(f"unknown format {out_format!r} (expected table, json or csv)", "--format")
    if as_json and out_format not in (None, "json"):
        raise InputError(f"--json is --format json: it cannot go with --format {out_format} (give one of them)", "--json")
    out_format = out_format or ("json" if as_json else "table")
    refuse_update(sparql)
    # The vocabulary's prefixes are declared for the query, not written into it, so positions
    # in a syntax error are the user's own.
    with open_kb(kb, endpoint) as store:
        try:
            result = store.query(sparql, prefixes=vocab.PREFIXES, allow_service=allow_service)
        except InputError as exc:
            missing = undeclared_prefix(sparql, vocab.PREFIXES)
            if missing:
                raise InputError(missing, "kb query") from None
            raise exc from None
    if out_format == "json":
        print_json(result.to_sparql_json())
        return
    if result.kind == "ask":
        typer.echo("true" if result.boolean else "false")
        return
    if result.kind == "graph":
        for s, p, o in result.triples:
            typer.echo(f"{s.n3()} {p.n3()} {o.n3()} .")
        return
    if out_format == "csv":
        buf = io.StringIO()
        writer = csv.writer(buf, lineterminator="\n")
        writer.writerow(result.variables)
        for row in result.rows:
            writer.writerow([row[v].value if v in row else "" for v in result.variables])
        sys.stdout.write(buf.getvalue())
        return
    from rich.table import Table

    table = Table(show_lines=False)
    for var in result.variables:
        table.add_column(var, overflow="fold")
    for row in result.rows:
        table.add_row(*[_short(row[v].value) if v in row else "" for v in result.variables])
    console().print(table)
    console().print(f"{len(result.rows)} rows")


def _short(value: str) -> str:
    from assemplanner.knowledge import vocab

    for prefix, ns in (("ap:", vocab.NS), ("id:", vocab.ID)):
        if value.startswith(ns):
            return prefix + value[len(ns):]
    return value


@kb_app.command("export")
def export(
    out_format: str = typer.Option("trig", "--format", "-f", help="trig, nquads (keep the document graphs), turtle, ntriples or jsonld."),
    output: Optional[Path] = typer.Option(None, "--output", "-o", help="Write to this file (atomically) instead of stdout."),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
) -> None:
    """Export the knowledge base as RDF."""
    from assemplanner.errors import InputError
    from assemplanner.knowledge.store import EXPORT_FORMATS

    if out_format not in EXPORT_FORMATS:
        raise InputError(f"unknown format {out_format!r} (expected one of {', '.join(EXPORT_FORMATS)})", "--format")
    with open_kb(kb, endpoint) as store:
        data = store.dump(out_format)
    if output is None:
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
        return
    output = output.resolve()
    try:
        fd, tmp = tempfile.mkstemp(dir=output.parent, prefix=f".{output.name}.")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, output)
    except OSError as exc:
        raise InputError(f"cannot write the export: {exc.strerror}", str(output)) from None
    console(stderr=True).print(f"wrote {len(data)} bytes to {output}")


@kb_app.command("remove")
def remove(
    document: str = typer.Argument(..., help="The document's name, as `kb list` shows it.", show_default=False),
    kb: Optional[Path] = KbOpt,
    endpoint: Optional[str] = EndpointOpt,
    as_json: bool = JsonOpt,
) -> None:
    """Remove a document (its named graph) from the knowledge base."""
    with open_kb(kb, endpoint, write=True) as store:
        info = store.remove_document(Path(document).name)
    if as_json:
        print_json({"removed": info.to_dict()})
    else:
        console().print(f"removed {info.name} ({info.triples} triples)")


@kb_app.command("validate")
def validate(kb: Optional[Path] = KbOpt, endpoint: Optional[str] = EndpointOpt, as_json: bool = JsonOpt) -> None:
    """Report conflicts (one part number, two names), errors and gaps. Exit 1 on errors or conflicts."""
    from assemplanner.knowledge.validate import validate as run

    with open_kb(kb, endpoint) as store:
        findings = run(store)
    failing = [f for f in findings if f.level in ("error", "conflict")]
    if as_json:
        print_json({"location": store.location, "ok": not failing, "findings": [f.to_dict() for f in findings]})
    else:
        from rich.markup import escape

        out = console()
        colour = {"error": "bold red", "conflict": "yellow", "warning": "dim"}
        for f in findings:
            where = f"{escape(f.where)}: " if f.where else ""
            out.print(f"[{colour[f.level]}]{f.level}[/] {where}{escape(f.message)}")
        counts = {lvl: sum(1 for f in findings if f.level == lvl) for lvl in colour}
        out.print(f"{counts['error']} errors, {counts['conflict']} conflicts, {counts['warning']} warnings")
    if failing:
        raise typer.Exit(1)


@kb_app.command("stats")
def stats(kb: Optional[Path] = KbOpt, endpoint: Optional[str] = EndpointOpt, as_json: bool = JsonOpt) -> None:
    """Counts: documents, triples, products, steps, parts, tools."""
    with open_kb(kb, endpoint) as store:
        data = store.stats()
    if as_json:
        print_json(data)
        return
    from rich.table import Table

    table = Table(title=f"Knowledge base {data.pop('location')}", title_justify="left", show_header=False)
    for key, value in data.items():
        table.add_row(key.replace("_", " "), str(value))
    console().print(table)
