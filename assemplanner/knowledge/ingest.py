"""Ingest: files and folders -> checked documents -> one atomic graph write per document.

Each document is all-or-nothing: it is read, checked and turned into triples in memory, and
only then written with one transaction (store.KnowledgeBase.write_graphs). A document that
fails leaves the store exactly as it was; the others still go in. Re-ingesting an unchanged
document (same name, same sha256, same reader) writes nothing.

RDF files are loaded as they are into their own named graph, with a provenance node added.
An N-Quads or TriG file whose graphs are AssemPlanner document graphs (a `kb export`) restores
those documents' graphs as they were, so export followed by ingest is a backup and restore.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import AssemPlannerError, InputError
from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.model import Document, check_document
from assemplanner.knowledge.readers import RDF_SUFFIXES, SUFFIXES, binary_format, detect_format, read_binary, read_products
from assemplanner.knowledge.readers.common import decode
from assemplanner.knowledge.store import KnowledgeBase, STORE_DIRNAME

# Files in a knowledge-base folder that are not process documents.
NOT_DOCUMENTS = {"readme.md", "operation_types.json", "store.lock"}


@dataclass
class IngestResult:
    path: str
    name: str
    status: str  # added | replaced | unchanged | failed
    reader: str = ""
    products: list[str] = field(default_factory=list)
    steps: int = 0
    triples: int = 0
    error: Optional[str] = None
    # What the readers noted (a column not read, a note line, a second reading of a name); kb validate shows them too.
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {k: val for k, val in self.__dict__.items() if val not in (None, [], "")}


def expand_paths(paths: list[Path]) -> list[Path]:
    """Files as given; folders walked recursively for document files (not the store, not hidden)."""
    out: list[Path] = []
    for path in paths:
        if path.is_dir():
            for p in sorted(path.rglob("*")):
                rel = p.relative_to(path).parts
                # scenes/ holds the folder's scene graphs (assemplanner.scene.scene_path), not process documents.
                if any(part.startswith(".") or part in (STORE_DIRNAME, "scenes") or part.endswith(".index") for part in rel):
                    continue
                if (p.is_file() and p.suffix.lower() in SUFFIXES and p.name.lower() not in NOT_DOCUMENTS
                        and not _json_data_not_document(p)):
                    out.append(p)
        elif path.exists():
            out.append(path)
        else:
            raise InputError("no such file or folder", str(path))
    return list(dict.fromkeys(out))


def _json_data_not_document(path: Path) -> bool:
    """A .json file found in a folder that is valid JSON but not a document model (an object
    with "products"), such as the paper's question lists beside its documents: a folder walk
    skips it. A file named on its own is always read (and its errors reported)."""
    if path.suffix.lower() != ".json":
        return False
    try:
        data = json.loads(path.read_bytes())
    except (OSError, ValueError):
        return False  # not readable JSON: let the reader report where
    return not (isinstance(data, dict) and "products" in data)


def read_document(path: Path, fmt: str = "auto", extractor: str = "rules", client: Any = None) -> tuple[Document, dict[str, list[str]]]:
    """Read and check one file; return the document and the statements of each graph it writes."""
    from assemplanner.knowledge.rdf import document_triples

    source = str(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot read the file: {exc.strerror}", source) from None
    sha = hashlib.sha256(data).hexdigest()
    name = path.name
    if fmt == "rdf" or (fmt == "auto" and path.suffix.lower() in RDF_SUFFIXES):
        doc = Document(name=name, source=source, reader="rdf", sha256=sha)
        return doc, _rdf_graphs(doc, data, path.suffix.lower())
    binary = binary_format(source, fmt)
    if binary:  # .xlsx, .docx, .pdf: read from their bytes
        reader, products = read_binary(data, source, binary, extractor, client)
        doc = Document(name=name, source=source, reader=reader, sha256=sha, products=products)
        check_document(doc)
        return doc, {v.graph_iri(name): document_triples(doc)}
    text = decode(data, source)
    if not text.strip():
        raise InputError("the document is empty", f"{source}:1")
    if extractor == "llm":
        from assemplanner.knowledge.readers.llm_extractor import extract

        if client is None:
            raise InputError("--extractor llm needs a model (--model or $ASSEMPLANNER_MODEL)", "--extractor")
        products, reader = extract(text, source, client), "llm"
    elif extractor != "rules":
        raise InputError(f"unknown extractor {extractor!r} (expected rules or llm)", "--extractor")
    else:
        reader = detect_format(text, source) if fmt == "auto" else fmt
        products = read_products(text, source, reader)
    doc = Document(name=name, source=source, reader=reader, sha256=sha, products=products)
    check_document(doc)
    return doc, {v.graph_iri(name): document_triples(doc)}


def _rdf_graphs(doc: Document, data: bytes, suffix: str) -> dict[str, list[str]]:
    import pyoxigraph as ox

    from assemplanner.knowledge.rdf import document_triples

    fmt_name = RDF_SUFFIXES.get(suffix, "TURTLE")
    try:
        quads = list(ox.parse(data, format=getattr(ox.RdfFormat, fmt_name), base_iri=v.document_iri(doc.name)))
    except SyntaxError as exc:
        line = getattr(exc, "lineno", None)
        raise InputError(f"invalid {fmt_name.replace('_', '-').title()}: {exc.msg if hasattr(exc, 'msg') else exc}",
                         f"{doc.source}:{line}" if line else doc.source) from None
    if not quads:
        raise InputError("the RDF document has no triples", f"{doc.source}:1")
    graphs: dict[str, list[str]] = {}
    own = v.graph_iri(doc.name)
    for q in quads:
        g = q.graph_name
        target = g.value if isinstance(g, ox.NamedNode) and g.value.startswith(v.GRAPH) else own
        graphs.setdefault(target, []).append(f"{q.subject} {q.predicate} {q.object} .")
    if own in graphs:
        graphs[own] += document_triples(doc)
    return graphs


def _unchanged(path: Path, before: Optional[tuple[str, str]], fmt: str, extractor: str) -> bool:
    """Same bytes, same reader as the stored document: known without reading the document."""
    if before is None or extractor != "rules" or path.suffix.lower() in RDF_SUFFIXES or fmt == "rdf":
        return False  # an RDF file may restore other documents' graphs: it is read to know
    try:
        data = path.read_bytes()
    except OSError:
        return False
    if hashlib.sha256(data).hexdigest() != before[0]:
        return False
    try:
        if binary_format(str(path), fmt):  # .xlsx, .docx, .pdf: the reader is known only by reading
            return False
    except AssemPlannerError:
        return False
    if fmt != "auto":
        return fmt == before[1]
    try:
        return detect_format(decode(data, str(path)), str(path)) == before[1]
    except AssemPlannerError:
        return False


def ingest_paths(
    kb: KnowledgeBase,
    paths: list[Path],
    fmt: str = "auto",
    extractor: str = "rules",
    client: Any = None,
    progress: Optional[Callable[[Path], None]] = None,
) -> list[IngestResult]:
    """Ingest every document under `paths` into a knowledge base opened for writing."""
    from assemplanner.knowledge.optypes import TABLE_NAME, using_table

    folder = getattr(kb, "folder", None)
    with using_table(folder / TABLE_NAME if folder else None):
        return _ingest(kb, paths, fmt, extractor, client, progress)


def _as_stored(kb: KnowledgeBase, result: IngestResult, reader: str) -> None:
    """An unchanged document's row says what the store holds for it (its `reader` as the store's fingerprints give
    it), whether or not it was read again (text documents are known unchanged without reading; .xlsx, .docx and .pdf
    are read to know), and that it wrote no triples."""
    products = kb.document_products(result.name)
    result.reader, result.triples = reader, 0
    result.products = [p["id"] for p in products]
    result.steps = sum(p["steps"] for p in products)
    result.warnings = [f"{result.name}: product {p['id']}: {note}" for p in products for note in p["notes"]]


def _ingest(kb, paths, fmt, extractor, client, progress) -> list[IngestResult]:
    results: list[IngestResult] = []
    known = kb.fingerprints()  # name -> (sha256, reader)
    for path in expand_paths([Path(p) for p in paths]):
        if progress:
            progress(path)
        result = IngestResult(path=str(path), name=path.name, status="failed")
        try:
            if _unchanged(path, known.get(path.name), fmt, extractor):
                result.status = "unchanged"
                _as_stored(kb, result, known[path.name][1])
                results.append(result)
                continue
            doc, graphs = read_document(path, fmt, extractor, client)
            result.reader = doc.reader
            result.products = [p.id for p in doc.products]
            result.steps = sum(len(p.steps) for p in doc.products)
            result.warnings = [f"{doc.name}: product {p.id}: {note}" for p in doc.products for note in p.notes]
            result.triples = sum(len(s) for s in graphs.values())
            before = known.get(doc.name)
            restored = [g for g in graphs if g != v.graph_iri(doc.name)]
            fingerprint = (doc.sha256, doc.reader)
            del doc  # the model is no longer needed: free it before the store's write needs the memory
            if before == fingerprint and not restored:
                result.status = "unchanged"
                _as_stored(kb, result, before[1])
            else:
                kb.write_graphs(graphs)
                result.status = "replaced" if before else "added"
                # A restored export may bring other documents' graphs: then ask the store again.
                known = kb.fingerprints() if restored else {**known, result.name: fingerprint}
            del graphs
        except AssemPlannerError as exc:
            result.error = str(exc)
        results.append(result)
    return results

