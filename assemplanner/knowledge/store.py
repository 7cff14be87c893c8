"""The knowledge-base store: an on-disk pyoxigraph database, or a remote SPARQL 1.1 server.

One named graph per document, holding the document's triples and its provenance. Every
write of a document is atomic: a small one is ONE SPARQL update (drop its graph, insert the
new content), which both Oxigraph and remote servers execute as a single transaction; a large
one on the embedded store is bulk-loaded into a hard-linked copy of the database, which then
takes the store's place in one atomic folder exchange (pyoxigraph's transactions hold the
whole write in memory; its bulk loader is three times faster and bounded). Either way a crash
or a kill midway leaves the previous content intact, and nothing half-written is ever visible.

Writers of a local store serialise on an fcntl lock file beside the database and wait for it
a bounded time (ASSEMPLANNER_LOCK_TIMEOUT seconds, default 10), then fail with a clear
"in use" error (exit 3). Readers open the database read-only under a shared lock that writers
take exclusively only while the files change (a commit and its flush, the exchange), so a
reader waits for a commit, never for a whole ingest, and never opens a half-written state.
A store is created under the writer lock in a staging folder and moved into place whole. A
killed writer's write-ahead log is recovered once, by the next open, instead of being replayed
by every reader.

Results come back as `Term`s, the same for both back ends, so `kb query --format json`
writes the W3C SPARQL 1.1 Query Results JSON format from either.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import os
import time
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Optional

from assemplanner.errors import ExternalError, InputError, StoreBusy, Unavailable
from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.model import PartUsage, Product, Step

STORE_DIRNAME = "store"


# ---------------------------------------------------------------------------- terms and results


@dataclass(frozen=True)
class Term:
    kind: str  # "uri" | "literal" | "bnode" | "triple"
    value: str
    datatype: Optional[str] = None
    lang: Optional[str] = None

    def python(self) -> Any:
        """The value as Python: integers and decimals as numbers, booleans as bool, else str."""
        if self.kind == "literal" and self.datatype:
            dt = self.datatype
            try:
                if dt.endswith(("#integer", "#int", "#long", "#nonNegativeInteger", "#positiveInteger")):
                    return int(self.value)
                if dt.endswith(("#decimal", "#double", "#float")):
                    return float(self.value)
                if dt.endswith("#boolean"):
                    return self.value in ("true", "1")
            except ValueError:
                return self.value
        return self.value

    def to_json(self) -> dict[str, str]:
        d = {"type": self.kind, "value": self.value}
        if self.datatype and self.datatype != v.XSD + "string":
            d["datatype"] = self.datatype
        if self.lang:
            d["xml:lang"] = self.lang
        return d

    def n3(self) -> str:
        from assemplanner.knowledge.rdf import iri, literal

        if self.kind == "uri":
            return iri(self.value)
        if self.kind == "bnode":
            return f"_:{self.value}"
        if self.kind == "literal":
            text = literal(self.value)
            if self.lang:
                return f"{text}@{self.lang}"
            if self.datatype and self.datatype != v.XSD + "string":
                return f"{text}^^<{self.datatype}>"
            return text
        return self.value

    @staticmethod
    def from_json(d: dict[str, str]) -> "Term":
        kind = d["type"]
        if kind == "typed-literal":  # SPARQL XML-era JSON from some servers
            kind = "literal"
        return Term(kind, d["value"], d.get("datatype"), d.get("xml:lang"))


@dataclass
class QueryResult:
    kind: str  # "select" | "ask" | "graph"
    variables: list[str] = field(default_factory=list)
    rows: list[dict[str, Term]] = field(default_factory=list)
    boolean: Optional[bool] = None
    triples: list[tuple[Term, Term, Term]] = field(default_factory=list)

    def to_sparql_json(self) -> dict[str, Any]:
        """W3C SPARQL 1.1 Query Results JSON Format."""
        if self.kind == "ask":
            return {"head": {}, "boolean": bool(self.boolean)}
        if self.kind == "graph":
            variables = ["subject", "predicate", "object"]
            rows = [dict(zip(variables, t)) for t in self.triples]
        else:
            variables, rows = self.variables, self.rows
        return {
            "head": {"vars": variables},
            "results": {"bindings": [{k: t.to_json() for k, t in row.items() if t is not None} for row in rows]},
        }


@dataclass
class DocumentInfo:
    name: str
    graph: str
    sha256: str
    reader: str
    source: str
    triples: int = 0

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def _from_ox(term: Any) -> Optional[Term]:
    import pyoxigraph as ox

    if term is None:
        return None
    if isinstance(term, ox.NamedNode):
        return Term("uri", term.value)
    if isinstance(term, ox.BlankNode):
        return Term("bnode", term.value)
    if isinstance(term, ox.Literal):
        return Term("literal", term.value, term.datatype.value if term.language is None else None, term.language)
    return Term("triple", str(term))


# ---------------------------------------------------------------------------- the common interface


class KnowledgeBase:
    """What every command sees: SPARQL, documents as named graphs, products as models."""

    location: str

    # -- back-end primitives
    def query(self, sparql: str, *, union: bool = True, prefixes: Optional[dict[str, str]] = None,
              allow_service: bool = False) -> QueryResult:
        """Run a query. `prefixes` are declared for it without changing its text (so a syntax
        error's position is the caller's own); the embedded store refuses SERVICE unless
        `allow_service`, so it never reaches the network unasked."""
        raise NotImplementedError

    def update(self, sparql: str) -> None:
        raise NotImplementedError

    def close(self) -> None:
        pass

    def __enter__(self) -> "KnowledgeBase":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    # -- built on them
    def select(self, sparql: str, **bindings: Any) -> list[dict[str, Term]]:
        """A SELECT with `?name` variables bound to Python values, safely (VALUES, escaped)."""
        return self.query(bind(sparql, bindings), union=False).rows

    def documents(self) -> list[DocumentInfo]:
        rows = self.select(
            v.SPARQL_PREFIXES
            + """SELECT ?g ?name ?sha ?reader ?source (COUNT(*) AS ?n) WHERE {
                 GRAPH ?g { ?d a ap:Document ; ap:documentName ?name .
                            OPTIONAL { ?d ap:sha256 ?sha } OPTIONAL { ?d ap:reader ?reader }
                            OPTIONAL { ?d dcterms:source ?source } ?s ?p ?o } }
               GROUP BY ?g ?name ?sha ?reader ?source ORDER BY ?name"""
        )
        return [
            DocumentInfo(
                name=r["name"].value,
                graph=r["g"].value,
                sha256=r["sha"].value if r.get("sha") else "",
                reader=r["reader"].value if r.get("reader") else "",
                source=r["source"].value if r.get("source") else "",
                triples=int(r["n"].value),
            )
            for r in rows
        ]

    def fingerprints(self) -> dict[str, tuple[str, str]]:
        """Document name -> (sha256, reader): what changed, without counting triples (cheap)."""
        rows = self.select(
            v.SPARQL_PREFIXES
            + """SELECT ?name ?sha ?reader WHERE { GRAPH ?g { ?d a ap:Document ; ap:documentName ?name .
                 OPTIONAL { ?d ap:sha256 ?sha } OPTIONAL { ?d ap:reader ?reader } } }"""
        )
        return {
            r["name"].value: (r["sha"].value if r.get("sha") else "", r["reader"].value if r.get("reader") else "")
            for r in rows
        }

    def document(self, name: str) -> Optional[DocumentInfo]:
        return next((d for d in self.documents() if d.name == name), None)

    def document_products(self, name: str) -> list[dict[str, Any]]:
        """The products one document holds, reading its graph only: {"id", "steps", "notes"}, in source-line order
        where the document has lines."""
        products: dict[str, dict[str, Any]] = {}
        for row in self.select(
            v.SPARQL_PREFIXES
            + """SELECT ?pid ?steps ?line ?note WHERE { GRAPH ?g { ?d a ap:Document ; ap:documentName ?name .
                 ?p a ap:Product ; ap:productId ?pid .
                 OPTIONAL { ?p ap:stepCount ?steps } OPTIONAL { ?p ap:sourceLine ?line } OPTIONAL { ?p ap:readingNote ?note } } }""",
            name=name,
        ):
            pid = row["pid"].value
            entry = products.setdefault(pid, {"id": pid, "steps": 0, "notes": [], "line": None})
            if row.get("steps"):
                entry["steps"] = int(row["steps"].value)
            if row.get("line"):
                entry["line"] = int(row["line"].value)
            if row.get("note") and row["note"].value not in entry["notes"]:
                entry["notes"].append(row["note"].value)
        ordered = sorted(products.values(), key=lambda p: (p["line"] is None, p["line"] or 0, _natural(p["id"])))
        return [{"id": p["id"], "steps": p["steps"], "notes": sorted(p["notes"])} for p in ordered]

    def write_graphs(self, graphs: dict[str, list[str]]) -> None:
        """Replace each named graph's content with the given N-Triples statements, in one transaction."""
        ops = []
        for graph, statements in graphs.items():
            # CLEAR empties it everywhere (Virtuoso's DROP leaves a graph it did not see created); DROP
            # then forgets the empty graph where the store keeps empty graphs (Oxigraph).
            ops.append(f"CLEAR SILENT GRAPH <{graph}>")
            ops.append(f"DROP SILENT GRAPH <{graph}>")
            if statements:
                body = "\n".join(statements)
                ops.append(f"INSERT DATA {{ GRAPH <{graph}> {{\n{body}\n}} }}")
        self.update(" ;\n".join(ops))

    def remove_document(self, name: str) -> DocumentInfo:
        info = self.document(name)
        if info is None:
            known = ", ".join(d.name for d in self.documents()) or "none"
            raise InputError(f"no document named {name!r} in the knowledge base (documents: {known})")
        self.update(f"CLEAR SILENT GRAPH <{info.graph}> ;\nDROP SILENT GRAPH <{info.graph}>")
        return info

    def products(self) -> list[dict[str, Any]]:
        rows = self.select(
            v.SPARQL_PREFIXES
            + """SELECT ?pid ?kind ?name ?steps ?g WHERE {
                 GRAPH ?g { ?p a ap:Product ; ap:productId ?pid . OPTIONAL { ?p ap:productKind ?kind }
                            OPTIONAL { ?p ap:stepCount ?steps }
                            ?d a ap:Document ; ap:documentName ?name . } } ORDER BY ?name"""
        )
        out = [
            {
                "id": r["pid"].value,
                "kind": r["kind"].value if r.get("kind") else "",
                "steps": int(r["steps"].value) if r.get("steps") else 0,
                "document": r["name"].value,
            }
            for r in rows
        ]
        return sorted(out, key=lambda p: (p["document"], _natural(p["id"])))

    def load_product(self, product_id: str) -> Product:
        """The product's process rebuilt from the store; InputError if it is not there."""
        from assemplanner.knowledge.rdf import PRODUCT_QUERY

        rows = self.select(PRODUCT_QUERY, wanted=product_id)
        if not rows:  # 'ball valve bv40' names product bv40, as the readers split it
            from assemplanner.knowledge.readers.naming import split_name

            kind, short = split_name(product_id)
            rows = self.select(PRODUCT_QUERY, wanted=short) if kind else []
        if not rows:
            raise InputError(f"product {product_id!r} is not in the knowledge base ({self.location})")
        graphs = sorted({r["g"].value for r in rows})
        if len(graphs) > 1:
            names = ", ".join(v.document_name_from_graph(g) or g for g in graphs)
            raise InputError(f"product {product_id} is defined by several documents ({names}); remove one")
        graph = graphs[0]
        first = rows[0]
        product = Product(
            id=first["pid"].value if first.get("pid") else product_id,  # as the document writes it ('BV40' finds bv40)
            kind=first["kind"].value if first.get("kind") else "product",
            title=first["title"].value if first.get("title") else None,
            line=first["line"].python() if first.get("line") else None,
            location=first["loc"].value if first.get("loc") else None,
        )
        product.notes = sorted(r["note"].value for r in self.select(
            v.SPARQL_PREFIXES + "SELECT ?note WHERE { GRAPH ?g { ?p a ap:Product ; ap:readingNote ?note } }",
            g=Term("uri", graph)))
        steps: dict[str, Step] = {}
        for r in rows:
            if r["step"].value in steps:
                continue
            steps[r["step"].value] = Step(
                index=r["index"].python(),
                operation=r["op"].value,
                description=r["desc"].value if r.get("desc") else "",
                op_code=r["code"].value if r.get("code") else None,
                op_type=r["type"].value if r.get("type") else "other",
                duration=r["dur"].python() if r.get("dur") else None,
                line=r["sline"].python() if r.get("sline") else None,
                location=r["sloc"].value if r.get("sloc") else None,
                text=r["text"].value if r.get("text") else "",
            )
        for r in self.select(
            v.SPARQL_PREFIXES
            + "SELECT ?s ?pred WHERE { GRAPH ?g { ?s ap:predecessor ?pred } } ",
            g=Term("uri", graph),
        ):
            if r["s"].value in steps and r["pred"].value in steps:
                step = steps[r["s"].value]
                step.predecessors = sorted((step.predecessors or []) + [steps[r["pred"].value].index])
        for r in self.select(
            v.SPARQL_PREFIXES + "SELECT ?s ?name WHERE { GRAPH ?g { ?s ap:usesTool ?t . ?t rdfs:label ?name } }",
            g=Term("uri", graph),
        ):
            if r["s"].value in steps:
                steps[r["s"].value].tools.append(r["name"].value)
        usage_rows = self.select(
            v.SPARQL_PREFIXES
            + """SELECT ?s ?k ?name ?num ?qty ?role ?prev WHERE { GRAPH ?g {
                   ?s ap:hasPartUsage ?u . ?u ap:partName ?name .
                   OPTIONAL { ?u ap:usageIndex ?k } OPTIONAL { ?u ap:part/ap:partNumber ?num }
                   OPTIONAL { ?u ap:quantity ?qty } OPTIONAL { ?u ap:role ?role }
                   OPTIONAL { ?u ap:previousAssembly ?prev } } } ORDER BY ?s ?k""",
            g=Term("uri", graph),
        )
        for r in usage_rows:
            if r["s"].value in steps:
                steps[r["s"].value].parts.append(
                    PartUsage(
                        name=r["name"].value,
                        part_number=r["num"].value if r.get("num") else None,
                        quantity=r["qty"].python() if r.get("qty") else None,
                        role=v.ROLE_FROM_IRI.get(r["role"].value) if r.get("role") else None,
                        previous_assembly=bool(r["prev"].python()) if r.get("prev") else False,
                    )
                )
        product.steps = sorted(steps.values(), key=lambda s: s.index)
        for s in product.steps:
            s.tools.sort()
        # The store keeps the effective precedence; a document-order chain reads back as implicit.
        chain = [(a.index, b.index) for a, b in zip(product.steps, product.steps[1:])]
        explicit = [(p, s.index) for s in product.steps for p in (s.predecessors or [])]
        source = first["src"].value if first.get("src") else ""
        if sorted(explicit) == sorted(chain) and source != "explicit":
            for s in product.steps:
                s.predecessors = None
        return product

    def stats(self) -> dict[str, Any]:
        def count(pattern: str) -> int:
            rows = self.select(v.SPARQL_PREFIXES + f"SELECT (COUNT(DISTINCT ?x) AS ?n) WHERE {{ GRAPH ?g {{ {pattern} }} }}")
            return int(rows[0]["n"].value) if rows else 0

        docs = self.documents()
        return {
            "location": self.location,
            "documents": len(docs),
            "triples": sum(d.triples for d in docs),
            "products": count("?x a ap:Product"),
            "steps": count("?x a ap:Step"),
            "parts": count("?x a ap:Part"),
            "part_usages": count("?x a ap:PartUsage"),
            "tools": count("?x a ap:Tool"),
            "operation_types": count("?s ap:operationType ?x"),
        }

    def dump(self, fmt: str) -> bytes:
        """All named graphs in an RDF serialisation (nquads, trig, turtle, ntriples, jsonld)."""
        raise NotImplementedError


def bind(sparql: str, bindings: dict[str, Any]) -> str:
    """Bind `?name` variables with a VALUES block; values are RDF terms written safely.

    User text never reaches a query unescaped: strings become escaped literals, so a
    crafted value can only ever be a (strange) string.

    The VALUES block joins the outermost WHERE group, so a FILTER that uses a bound variable
    must stand in that group too: inside `GRAPH ?g { ... }` it cannot see the binding.
    """
    if not bindings:
        return sparql
    from assemplanner.knowledge.rdf import literal

    names, terms = [], []
    for name, value in bindings.items():
        if not name.isidentifier():
            raise ValueError(f"bad variable name {name!r}")
        names.append(f"?{name}")
        terms.append(value.n3() if isinstance(value, Term) else literal(value))
    values = f"VALUES ({' '.join(names)}) {{ ({' '.join(terms)}) }}"
    # Put the VALUES block inside the outermost WHERE group so it constrains every pattern.
    where = sparql.upper().find("WHERE")
    brace = sparql.find("{", where if where >= 0 else 0)
    if brace < 0:
        raise ValueError("query has no group to bind into")
    return sparql[: brace + 1] + "\n  " + values + "\n" + sparql[brace + 1 :]


def _natural(text: str) -> tuple:
    import re

    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text.lower()))


# ---------------------------------------------------------------------------- embedded store

# Writers hold WRITER_LOCK for their whole session; COMMIT_LOCK is held exclusively only while
# a writer changes the database files (a commit and its flush, a store swap, a recovery) and
# shared by every reader for as long as it has the database open. pyoxigraph documents a
# read-only open during a write as undefined behaviour; this makes it never happen, and a
# reader waits only for a commit, never for a whole ingest.
LOCK_NAME = "store.lock"
COMMIT_LOCK_NAME = "store.commit.lock"
STAGING_PREFIX = ".store.staging-"
# A document with at least this many statements is written by the swap (bulk load into a
# copy of the store, then one atomic directory exchange) instead of one big transaction:
# pyoxigraph's transactions hold the whole write in memory (2.4 GB for a million quads).
SWAP_THRESHOLD = 20_000
# A write-ahead log larger than this, found by a reader, is a killed writer's leftover: it is
# recovered once under the lock instead of being replayed by every read-only open.
WAL_RECOVER_BYTES = 8 << 20
BULK_SLICE = 250_000


def _kill_point(name: str) -> None:
    """Fault tests: ASSEMPLANNER_KILL_AT=name makes the process SIGKILL itself here (a real kill)."""
    if os.environ.get("ASSEMPLANNER_KILL_AT") == name:
        import signal

        os.kill(os.getpid(), signal.SIGKILL)


class _Flock:
    """An fcntl lock on a file beside the store, waited for up to a timeout."""

    def __init__(self, path: Path, location: str):
        self.path = path
        self.location = location
        self.fd: Optional[int] = None

    def acquire(self, exclusive: bool, timeout: float, what: str) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        deadline = time.monotonic() + timeout
        mode = (fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH) | fcntl.LOCK_NB
        while True:
            try:
                fcntl.flock(fd, mode)
                break
            except OSError as exc:
                if exc.errno not in (errno.EAGAIN, errno.EACCES):
                    os.close(fd)
                    raise
                if time.monotonic() >= deadline:
                    holder = os.pread(fd, 64, 0).decode(errors="replace").strip() if exclusive else ""
                    os.close(fd)
                    pid = f" (pid {holder})" if holder else ""
                    raise StoreBusy(
                        f"the knowledge base is in use by another process{pid}, {what}; waited {timeout:g} s "
                        "(set ASSEMPLANNER_LOCK_TIMEOUT to wait longer)",
                        self.location,
                    ) from None
                time.sleep(0.02)
        self.fd = fd

    def try_acquire(self) -> bool:
        try:
            self.acquire(True, 0.0, "")
            return True
        except StoreBusy:
            return False

    def mark(self) -> None:
        assert self.fd is not None
        os.ftruncate(self.fd, 0)
        os.pwrite(self.fd, str(os.getpid()).encode(), 0)

    def release(self) -> None:
        if self.fd is not None:
            fd, self.fd = self.fd, None
            os.close(fd)  # closing the descriptor drops the flock


def _lock_timeout() -> float:
    try:
        return float(os.environ.get("ASSEMPLANNER_LOCK_TIMEOUT", "10"))
    except ValueError:
        raise InputError("ASSEMPLANNER_LOCK_TIMEOUT must be a number of seconds", "ASSEMPLANNER_LOCK_TIMEOUT") from None


def wal_bytes(store_dir: Path) -> int:
    """The size of the store's write-ahead log (RocksDB's *.log files)."""
    try:
        return sum(p.stat().st_size for p in Path(store_dir).glob("*.log"))
    except OSError:
        return 0


def _exchange(a: Path, b: Path) -> bool:
    """Swap two directories atomically (Linux renameat2 RENAME_EXCHANGE); False where unsupported."""
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    AT_FDCWD, RENAME_EXCHANGE = -100, 2
    if fn(AT_FDCWD, os.fsencode(str(a)), AT_FDCWD, os.fsencode(str(b)), RENAME_EXCHANGE) != 0:
        err = ctypes.get_errno()
        if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
            return False
        raise OSError(err, os.strerror(err), str(a))
    return True


def _exchange_supported(folder: Path) -> bool:
    probe_a, probe_b = folder / f"{STAGING_PREFIX}probe-a-{os.getpid()}", folder / f"{STAGING_PREFIX}probe-b-{os.getpid()}"
    try:
        probe_a.mkdir(exist_ok=True)
        probe_b.mkdir(exist_ok=True)
        return _exchange(probe_a, probe_b)
    except OSError:
        return False
    finally:
        for p in (probe_a, probe_b):
            with contextlib.suppress(OSError):
                p.rmdir()


class LocalKnowledgeBase(KnowledgeBase):
    """A folder: process documents, and the pyoxigraph database in its `store/` subfolder.

    `write=True` takes the writer lock for the whole session. A store that does not exist yet
    is created under that lock in a staging folder and moved into place whole, after
    `on_create(kb)` (if given) has filled it: a concurrent reader sees no store or a finished
    one, never one half made.
    """

    def __init__(
        self,
        folder: Path,
        *,
        write: bool = False,
        store_dir: Optional[Path] = None,
        on_create: Optional[Callable[["LocalKnowledgeBase"], None]] = None,
    ):
        self.folder = Path(folder)
        self.store_dir = Path(store_dir or self.folder / STORE_DIRNAME)
        self.location = str(self.store_dir)
        self._write = write
        self._store = None
        self._creating = False
        self.created = False  # True when this session created the store
        lockdir = self.store_dir.parent
        self._writer = _Flock(lockdir / LOCK_NAME, self.location)
        self._commit = _Flock(lockdir / COMMIT_LOCK_NAME, self.location)
        try:
            if write:
                self._open_writer(on_create)
            else:
                self._open_reader()
        except BaseException:
            self.close()
            raise

    @property
    def exists(self) -> bool:
        return (self.store_dir / "CURRENT").exists()

    # -- opening
    def _open_reader(self) -> None:
        if not self.exists:
            return  # nothing ingested yet: an empty knowledge base
        timeout = _lock_timeout()
        self._commit.acquire(False, timeout, "committing a write")
        if wal_bytes(self.store_dir) > WAL_RECOVER_BYTES:
            # A writer was killed before its log was flushed: recover it once, as a writer,
            # rather than replay it in every read-only open. A live writer already did so.
            self._commit.release()
            if self._writer.try_acquire():
                try:
                    self._commit.acquire(True, timeout, "reading")
                    try:
                        self._recover()
                    finally:
                        self._commit.release()
                finally:
                    self._writer.release()
            self._commit.acquire(False, timeout, "committing a write")
        self._store = self._open(read_only=True)

    def _open_writer(self, on_create) -> None:
        timeout = _lock_timeout()
        self._writer.acquire(True, timeout, "writing")
        self._writer.mark()
        self._clean_staging()
        if not self.exists:
            self._create(on_create)
            return
        if wal_bytes(self.store_dir) <= WAL_RECOVER_BYTES:
            self._store = self._open(read_only=False)  # beside open readers: opening writes no data
            return
        self._commit.acquire(True, timeout, "reading")
        try:
            self._store = self._open(read_only=False)  # replays a killed writer's log, then flushes it
            self._store.flush()
        finally:
            self._commit.release()

    def _recover(self) -> None:
        store = self._open(read_only=False)
        with contextlib.suppress(OSError):
            store.flush()
        del store

    def _clean_staging(self) -> None:
        """Remove what killed writers left: staging copies and half-created stores (under the writer lock)."""
        import shutil

        parent = self.store_dir.parent
        if not parent.is_dir():
            return
        for p in parent.glob(STAGING_PREFIX + "*"):
            shutil.rmtree(p, ignore_errors=True)
        if self.store_dir.is_dir() and not self.exists:
            shutil.rmtree(self.store_dir, ignore_errors=True)

    def _create(self, on_create) -> None:
        import shutil

        staging = self.store_dir.parent / f"{STAGING_PREFIX}new-{os.getpid()}"
        self._store = self._open(read_only=False, path=staging)
        self._creating = True
        try:
            if on_create is not None:
                on_create(self)
            self._store.flush()
            _kill_point("creating")
        except BaseException:
            self._store = None
            shutil.rmtree(staging, ignore_errors=True)
            raise
        finally:
            self._creating = False
        self._store = None  # closes the database before it moves
        os.rename(staging, self.store_dir)  # atomic: readers see no store, or this one whole
        self.created = True
        self._store = self._open(read_only=False)

    def _open(self, read_only: bool, path: Optional[Path] = None):
        import pyoxigraph as ox

        where = str(path or self.store_dir)
        try:
            if read_only:
                return _open_read_only(ox, where)
            Path(where).mkdir(parents=True, exist_ok=True)
            return ox.Store(where)
        except OSError as exc:
            if "lock" in str(exc).lower():
                raise StoreBusy(f"the knowledge base is in use by another process ({exc})", self.location) from None
            raise InputError(f"cannot open the knowledge-base store: {exc}", self.location) from None

    def close(self) -> None:
        if self._store is not None:
            if self._write:
                with contextlib.suppress(OSError):
                    self._store.flush()
            self._store = None
        self._commit.release()
        if self._writer.fd is not None:
            with contextlib.suppress(OSError):
                os.ftruncate(self._writer.fd, 0)
        self._writer.release()

    # -- reading
    def query(self, sparql: str, *, union: bool = True, prefixes: Optional[dict[str, str]] = None,
              allow_service: bool = False) -> QueryResult:
        import pyoxigraph as ox

        if not allow_service and "service" in sparql.lower():
            from assemplanner.knowledge.userquery import refuse_service

            refuse_service(sparql)
        if self._store is None:  # no store yet: an empty knowledge base
            self._store = ox.Store()
        try:
            # Results are read inside the try: SERVICE calls and store errors surface while iterating.
            return _result(self._store.query(sparql, use_default_graph_as_union=union, prefixes=prefixes))
        except SyntaxError as exc:
            raise InputError(f"SPARQL syntax error: {exc}") from None
        except OSError as exc:
            if allow_service:
                raise Unavailable(f"the query failed: {exc}", self.location) from None
            raise InputError(f"query failed: {exc}", self.location) from None

    # -- writing
    def _check_writable(self) -> None:
        if not self._write or self._store is None:
            raise RuntimeError("knowledge base opened read-only")

    @contextlib.contextmanager
    def _committing(self):
        """Readers out while the files change; the log flushed before they come back."""
        if self._creating:  # a store nobody can see yet
            yield
            return
        self._commit.acquire(True, _lock_timeout(), "reading")
        try:
            yield
            _kill_point("committed")
            with contextlib.suppress(OSError):
                self._store.flush()  # what a commit leaves behind is small: no log for readers to replay
        finally:
            self._commit.release()

    def update(self, sparql: str) -> None:
        self._check_writable()
        with self._committing():
            try:
                self._store.update(sparql)
            except SyntaxError as exc:
                raise InputError(f"SPARQL update syntax error: {exc}") from None
            except OSError as exc:
                raise InputError(f"update failed: {exc}", self.location) from None

    def write_graphs(self, graphs: dict[str, list[str]]) -> None:
        """Replace each named graph's content, atomically: one transaction, or one swap when large."""
        self._check_writable()
        size = sum(len(s) for s in graphs.values())
        if self._creating:
            self._bulk_write(self._store, graphs)
        elif size >= SWAP_THRESHOLD and _exchange_supported(self.store_dir.parent):
            self._swap_write(graphs)
        else:
            super().write_graphs(graphs)

    def _bulk_write(self, store, graphs: dict[str, list[str]]) -> None:
        """Write with the bulk loader, which is not transactional: only into a store no one sees."""
        import pyoxigraph as ox

        for graph, statements in graphs.items():
            node = ox.NamedNode(graph)
            # Remove the old content in bounded batches (one huge DELETE would hold it all in memory).
            while store.contains_named_graph(node) and next(iter(store.quads_for_pattern(None, None, None, node)), None):
                store.update(f"DELETE {{ GRAPH <{graph}> {{ ?s ?p ?o }} }} WHERE {{ SELECT ?s ?p ?o WHERE {{ GRAPH <{graph}> {{ ?s ?p ?o }} }} LIMIT 100000 }}")
            # In slices: the bulk loader holds a whole call in memory (a million statements
            # in one call peak near 1 GB; slices of 250,000 near 250 MB, at the same speed).
            # Blank-node labels are scoped to one call, so statements with blank nodes go in one.
            step = BULK_SLICE if not any("_:" in st for st in statements) else max(len(statements), 1)
            for k in range(0, len(statements), step):
                chunk = "\n".join(statements[k:k + step]).encode("utf-8")
                store.bulk_load(chunk, format=ox.RdfFormat.N_TRIPLES, to_graph=node)
                del chunk
                _kill_point("bulk-slice")
        store.flush()

    def _swap_write(self, graphs: dict[str, list[str]]) -> None:
        """Bulk-load into a hard-linked copy of the store, then exchange the two folders in one step.

        A kill before the exchange leaves the store as it was (the copy is removed by the next
        writer); after it, the new content is whole. Readers are kept out only for the exchange.
        """
        import shutil

        staging = self.store_dir.parent / f"{STAGING_PREFIX}{os.getpid()}"
        shutil.rmtree(staging, ignore_errors=True)
        try:
            self._store.flush()
            self._store.backup(str(staging))  # hard links: cheap
            copy = self._open(read_only=False, path=staging)
            self._bulk_write(copy, graphs)
            del copy  # closed before it moves
            _kill_point("staged")
            self._commit.acquire(True, _lock_timeout(), "reading")
            try:
                self._store = None
                try:
                    if not _exchange(staging, self.store_dir):
                        raise OSError(errno.ENOTSUP, "atomic folder exchange is not supported here")
                    _kill_point("exchanged")
                finally:
                    self._store = self._open(read_only=False)
            finally:
                self._commit.release()
        finally:
            shutil.rmtree(staging, ignore_errors=True)  # the old store after the exchange, or the unused copy

    def dump(self, fmt: str) -> bytes:
        if self._store is None:
            return b""
        if fmt in QUAD_FORMATS:
            return self._store.dump(format=_OX_FORMATS[fmt]())
        return _serialize_union(self._store, fmt)


def _result(result: Any) -> QueryResult:
    import pyoxigraph as ox

    if isinstance(result, ox.QueryBoolean):
        return QueryResult("ask", boolean=bool(result))
    if isinstance(result, ox.QuerySolutions):
        variables = [var.value for var in result.variables]
        rows = []
        for solution in result:
            row = {}
            for name in variables:
                t = _from_ox(solution[name])
                if t is not None:
                    row[name] = t
            rows.append(row)
        return QueryResult("select", variables=variables, rows=rows)
    triples = [(_from_ox(t.subject), _from_ox(t.predicate), _from_ox(t.object)) for t in result]
    return QueryResult("graph", triples=triples)


def _ox_format(name: str):
    def get():
        import pyoxigraph as ox

        return getattr(ox.RdfFormat, name)

    return get


_OX_FORMATS = {
    "nquads": _ox_format("N_QUADS"),
    "trig": _ox_format("TRIG"),
    "turtle": _ox_format("TURTLE"),
    "ntriples": _ox_format("N_TRIPLES"),
    "jsonld": _ox_format("JSON_LD") ,
}
EXPORT_FORMATS = tuple(_OX_FORMATS)
QUAD_FORMATS = ("nquads", "trig")  # these keep each document's named graph


def _serialize_union(quads: Iterable[Any], fmt: str) -> bytes:
    """A triple format: the union of the named graphs, sorted so that exports are stable."""
    import pyoxigraph as ox

    triples = {ox.Triple(q.subject, q.predicate, q.object) for q in quads}
    return ox.serialize(sorted(triples, key=str), format=_OX_FORMATS[fmt](), prefixes=v.PREFIXES if fmt == "turtle" else None)


# ---------------------------------------------------------------------------- remote endpoint


class RemoteKnowledgeBase(KnowledgeBase):
    """A SPARQL 1.1 server: query at URL/query, update at URL/update (Oxigraph's layout).

    ASSEMPLANNER_ENDPOINT_QUERY / ASSEMPLANNER_ENDPOINT_UPDATE override the two URLs for
    servers laid out otherwise (Fuseki: /ds/sparql and /ds/update; GraphDB: /repositories/X
    and /repositories/X/statements; Virtuoso: /sparql for both). Named graphs are always
    addressed explicitly, so the server need not offer a union default graph.

    Requests are URL-encoded form POSTs (`query=` / `update=`), the one binding of the SPARQL
    1.1 protocol every server reads. Servers that want a login get HTTP basic or digest
    authentication, with credentials from ASSEMPLANNER_ENDPOINT_USER and
    ASSEMPLANNER_ENDPOINT_PASSWORD or from a netrc entry for the host ($NETRC, else ~/.netrc):
    never from the command line, and never written into a message.
    """

    def __init__(self, url: str, timeout: Optional[float] = None):
        parsed = urllib.parse.urlsplit(url)
        if parsed.scheme not in ("http", "https") or not parsed.hostname:
            shown = url if "@" not in url else "(a URL with credentials)"
            raise InputError(f"not an http(s) URL: {shown!r}", "--endpoint")
        if parsed.username is not None or parsed.password is not None:
            raise InputError(
                "credentials do not belong in the endpoint URL (they would show in process lists and logs); "
                "set ASSEMPLANNER_ENDPOINT_USER and ASSEMPLANNER_ENDPOINT_PASSWORD or add a netrc entry",
                "--endpoint",
            )
        path = parsed.path.rstrip("/")
        for suffix in ("/query", "/sparql", "/update"):
            if path.endswith(suffix):
                path = path[: -len(suffix)]
        base = urllib.parse.urlunsplit((parsed.scheme, parsed.netloc, path, parsed.query, ""))
        self.query_url = os.environ.get("ASSEMPLANNER_ENDPOINT_QUERY") or endpoint_url(base, "query")
        self.update_url = os.environ.get("ASSEMPLANNER_ENDPOINT_UPDATE") or endpoint_url(base, "update")
        for name, value in (("ASSEMPLANNER_ENDPOINT_QUERY", self.query_url), ("ASSEMPLANNER_ENDPOINT_UPDATE", self.update_url)):
            p = urllib.parse.urlsplit(value)
            if p.scheme not in ("http", "https") or not p.hostname or p.username is not None:
                raise InputError("not an http(s) URL without credentials", name)
        self.location = base
        if timeout is None:
            try:
                timeout = float(os.environ.get("ASSEMPLANNER_ENDPOINT_TIMEOUT", "30"))
            except ValueError:
                raise InputError("must be a number of seconds", "ASSEMPLANNER_ENDPOINT_TIMEOUT") from None
        self.timeout = timeout
        self._opener = _opener([self.query_url, self.update_url])

    def _post(self, url: str, field: str, text: str, accept: str) -> tuple[bytes, str]:
        body = urllib.parse.urlencode({field: text}).encode("ascii")
        req = urllib.request.Request(
            url, data=body, method="POST",
            headers={"Content-Type": "application/x-www-form-urlencoded; charset=UTF-8", "Accept": accept},
        )
        where = _redact(url)
        try:
            with self._opener.open(req, timeout=self.timeout) as resp:
                return resp.read(), resp.headers.get("Content-Type", "")
        except urllib.error.HTTPError as exc:
            detail = exc.read().decode("utf-8", "replace").strip().splitlines()
            msg = detail[0][:300] if detail else exc.reason
            if exc.code == 400:
                raise InputError(f"the SPARQL server rejected the request: {msg}", where) from None
            if exc.code in (401, 403):
                raise ExternalError(
                    f"the SPARQL server refused access (HTTP {exc.code}); set ASSEMPLANNER_ENDPOINT_USER and "
                    "ASSEMPLANNER_ENDPOINT_PASSWORD or a netrc entry for its host, with the rights it needs",
                    where,
                ) from None
            if exc.code in (502, 503, 504):
                raise Unavailable(f"the SPARQL server is unavailable (HTTP {exc.code}): {msg}", where) from None
            raise ExternalError(f"the SPARQL server answered HTTP {exc.code}: {msg}", where) from None
        except (urllib.error.URLError, OSError) as exc:
            reason = getattr(exc, "reason", exc)
            raise Unavailable(f"cannot reach the SPARQL server: {reason}", where) from None

    def query(self, sparql: str, *, union: bool = True, prefixes: Optional[dict[str, str]] = None,
              allow_service: bool = True) -> QueryResult:
        text = sparql
        if prefixes:
            declared = sparql.lower()
            head = "".join(f"PREFIX {p}: <{ns}> " for p, ns in prefixes.items() if f"prefix {p}:" not in declared)
            text = head + sparql  # on the first line, so the server's line numbers stay the user's
        accept = "application/sparql-results+json, application/n-triples;q=0.9, text/turtle;q=0.8"
        try:
            data, ctype = self._post(self.query_url, "query", text, accept)
        except InputError:
            # The server counts columns of line 1 in the declarations put before the user's text:
            # when the embedded parser finds the error too, its position is in the user's own text.
            _raise_local_syntax_error(sparql, prefixes)
            raise
        text = data.decode("utf-8")
        stripped = text.lstrip()
        if stripped.startswith("{") and "json" in (ctype or "json"):
            doc = json.loads(text)
            if "boolean" in doc:
                return QueryResult("ask", boolean=bool(doc["boolean"]))
            variables = doc.get("head", {}).get("vars", [])
            rows = [{k: Term.from_json(t) for k, t in b.items()} for b in doc["results"]["bindings"]]
            return QueryResult("select", variables=variables, rows=rows)
        import pyoxigraph as ox

        fmt = ox.RdfFormat.TURTLE if "turtle" in ctype else ox.RdfFormat.RDF_XML if "xml" in ctype else ox.RdfFormat.N_TRIPLES
        triples = [(_from_ox(t.subject), _from_ox(t.predicate), _from_ox(t.object)) for t in ox.parse(data, format=fmt)]
        return QueryResult("graph", triples=triples)

    def update(self, sparql: str) -> None:
        self._post(self.update_url, "update", sparql, "*/*")

    def dump(self, fmt: str) -> bytes:
        import pyoxigraph as ox

        quads = []
        for doc in self.documents():
            rows = self.select("SELECT ?s ?p ?o WHERE { GRAPH ?g { ?s ?p ?o } }", g=Term("uri", doc.graph))
            for r in rows:
                quads.append(_quad(r["s"], r["p"], r["o"], doc.graph))
        if fmt in QUAD_FORMATS:
            return ox.serialize(quads, format=_OX_FORMATS[fmt]())
        return _serialize_union(quads, fmt)


def _raise_local_syntax_error(sparql: str, prefixes: Optional[dict[str, str]]) -> None:
    """An InputError at the user's own line:column if pyoxigraph's parser rejects `sparql`.

    A query with SERVICE is left to the server (evaluating it here could reach the network)."""
    import pyoxigraph as ox

    from assemplanner.knowledge.userquery import service_clause

    if service_clause(sparql) is not None:
        return
    try:
        ox.Store().query(sparql, prefixes=prefixes)  # an empty in-memory store: parsed, nothing to evaluate
    except SyntaxError as exc:
        raise InputError(f"SPARQL syntax error: {exc}") from None
    except Exception:  # noqa: BLE001 - anything else is not a syntax error: the server's message stands
        return


def endpoint_url(base: str, leaf: str) -> str:
    """`leaf` appended to the path of `base` as a URL (its query string kept), not as a string."""
    p = urllib.parse.urlsplit(base)
    return urllib.parse.urlunsplit((p.scheme, p.netloc, p.path.rstrip("/") + "/" + leaf, p.query, ""))


def _redact(url: str) -> str:
    p = urllib.parse.urlsplit(url)
    return urllib.parse.urlunsplit((p.scheme, p.hostname + (f":{p.port}" if p.port else ""), p.path, "", ""))


def _credentials(url: str) -> Optional[tuple[str, str]]:
    user = os.environ.get("ASSEMPLANNER_ENDPOINT_USER")
    if user:
        return user, os.environ.get("ASSEMPLANNER_ENDPOINT_PASSWORD", "")
    import netrc

    host = urllib.parse.urlsplit(url).hostname or ""
    path = os.environ.get("NETRC") or os.path.expanduser("~/.netrc")
    if not os.path.isfile(path):
        return None
    try:
        entry = netrc.netrc(path).authenticators(host)
    except (netrc.NetrcParseError, OSError) as exc:
        raise InputError(f"cannot read the netrc file: {getattr(exc, 'msg', exc)}", path) from None
    if entry is None:
        return None
    login, _account, password = entry
    return login or "", password or ""


def _open_read_only(ox, where: str, attempts: int = 5):
    """A read-only open, retried when a writer removed a file the open was reading: a compacted table
    (RocksDB: RuntimeError "Corruption: IO error: No such file or directory") or the write-ahead log a
    writer's own open rotates away (FileNotFoundError "IO error: ... 000008.log: No such file")."""
    import time

    for attempt in range(attempts):
        try:
            return ox.Store.read_only(where)
        except (RuntimeError, FileNotFoundError) as exc:
            if "No such file or directory" not in str(exc) or attempt == attempts - 1:
                raise
            time.sleep(0.05 * (attempt + 1))


def _opener(urls: list[str]):
    handlers: list[Any] = []
    creds = _credentials(urls[0])
    if creds:
        manager = urllib.request.HTTPPasswordMgrWithDefaultRealm()
        manager.add_password(None, urls, creds[0], creds[1])
        handlers = [urllib.request.HTTPDigestAuthHandler(manager), urllib.request.HTTPBasicAuthHandler(manager)]
    return urllib.request.build_opener(*handlers)


def _quad(s: Term, p: Term, o: Term, graph: str):
    import pyoxigraph as ox

    def node(t: Term):
        if t.kind == "uri":
            return ox.NamedNode(t.value)
        if t.kind == "bnode":
            return ox.BlankNode(t.value)
        if t.lang:
            return ox.Literal(t.value, language=t.lang)
        return ox.Literal(t.value, datatype=ox.NamedNode(t.datatype) if t.datatype else None)

    return ox.Quad(node(s), node(p), node(o), ox.NamedNode(graph))


# ---------------------------------------------------------------------------- choosing a knowledge base


def default_home() -> Path:
    if os.environ.get("ASSEMPLANNER_HOME"):
        return Path(os.environ["ASSEMPLANNER_HOME"])
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "assemplanner"


def packaged_kb_dir() -> Path:
    """The default knowledge base's documents: package data when installed, kb/ in a source checkout."""
    package = Path(__file__).resolve().parents[1]
    for candidate in (package / "default_kb", package.parent / "kb"):
        if candidate.is_dir():
            return candidate
    raise InputError("the packaged default knowledge base is missing; reinstall assemplanner", str(package / "default_kb"))


def packaged_kb_documents() -> list[Path]:
    return [p for p in sorted(packaged_kb_dir().iterdir()) if _is_document(p)]


def _is_document(path: Path) -> bool:
    from assemplanner.knowledge.readers import SUFFIXES

    return path.is_file() and not path.name.startswith(".") and path.suffix.lower() in SUFFIXES and path.name.lower() != "readme.md"


def __getattr__(name: str) -> Any:
    # `open_knowledge_base` lives in knowledge/opening.py, above this module and ingest; the old
    # import path keeps working (resolved on first use, so this module still imports no ingest).
    if name == "open_knowledge_base":
        from assemplanner.knowledge.opening import open_knowledge_base

        return open_knowledge_base
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
