"""The knowledge-base store: an on-disk pyoxigraph database, or a remote SPARQL 1.1 server.

One named graph per document, holding the document's triples and its provenance. Every
write of a document is ONE SPARQL update (drop its graph, insert the new content), which
both Oxigraph and remote servers execute as a single transaction: a crash or a kill midway
leaves the previous content intact, and nothing half-written is ever visible.

Writers of a local store serialise on an fcntl lock file beside the database and wait for it
a bounded time (ASSEMPLANNER_LOCK_TIMEOUT seconds, default 10), then fail with a clear
"in use" error. Readers open the database read-only and never wait.

Results come back as `Term`s, the same for both back ends, so `kb query --format json`
writes the W3C SPARQL 1.1 Query Results JSON format from either.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import json
import os
import time
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Optional

from assemplanner.errors import ExternalError, InputError, StoreBusy
from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.model import PartUsage, Product, Step

STORE_DIRNAME = "store"
LOCK_NAME = "store.lock"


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
    def query(self, sparql: str, *, union: bool = True) -> QueryResult:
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

    def write_graphs(self, graphs: dict[str, list[str]]) -> None:
        """Replace each named graph's content with the given N-Triples statements, in one transaction."""
        ops = []
        for graph, statements in graphs.items():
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
        self.update(f"DROP GRAPH <{info.graph}>")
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
        )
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


class LocalKnowledgeBase(KnowledgeBase):
    """A folder: process documents, and the pyoxigraph database in its `store/` subfolder."""

    def __init__(self, folder: Path, *, write: bool = False, store_dir: Optional[Path] = None):
        self.folder = Path(folder)
        self.store_dir = store_dir or self.folder / STORE_DIRNAME
        self.location = str(self.store_dir)
        self._write = write
        self._lock_fd: Optional[int] = None
        self._store = None
        if write:
            self._acquire_lock()
            self._store = self._open(read_only=False)
        elif (self.store_dir / "CURRENT").exists():
            self._store = self._open(read_only=True)

    def _open(self, read_only: bool):
        import pyoxigraph as ox

        try:
            if read_only:
                return ox.Store.read_only(str(self.store_dir))
            self.store_dir.mkdir(parents=True, exist_ok=True)
            return ox.Store(str(self.store_dir))
        except OSError as exc:
            if "lock" in str(exc).lower():
                raise StoreBusy(f"the knowledge base is in use by another process ({exc})", self.location) from None
            raise InputError(f"cannot open the knowledge-base store: {exc}", self.location) from None

    def _acquire_lock(self) -> None:
        self.store_dir.parent.mkdir(parents=True, exist_ok=True)
        path = self.store_dir.parent / LOCK_NAME
        timeout = float(os.environ.get("ASSEMPLANNER_LOCK_TIMEOUT", "10"))
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        deadline = time.monotonic() + timeout
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except OSError as exc:
                if exc.errno not in (errno.EAGAIN, errno.EACCES):
                    os.close(fd)
                    raise
                if time.monotonic() >= deadline:
                    holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "unknown"
                    os.close(fd)
                    raise StoreBusy(
                        f"the knowledge base is in use by another process (pid {holder}); waited {timeout:g} s "
                        "(set ASSEMPLANNER_LOCK_TIMEOUT to wait longer)",
                        self.location,
                    ) from None
                time.sleep(0.05)
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        self._lock_fd = fd

    def close(self) -> None:
        if self._store is not None:
            if self._write:
                with contextlib.suppress(OSError):
                    self._store.flush()
            self._store = None
        if self._lock_fd is not None:
            with contextlib.suppress(OSError):
                os.ftruncate(self._lock_fd, 0)
            os.close(self._lock_fd)
            self._lock_fd = None

    def query(self, sparql: str, *, union: bool = True) -> QueryResult:
        import pyoxigraph as ox

        if self._store is None:  # no store yet: an empty knowledge base
            self._store = ox.Store()
        try:
            result = self._store.query(sparql, use_default_graph_as_union=union)
        except SyntaxError as exc:
            raise InputError(f"SPARQL syntax error: {exc}") from None
        except OSError as exc:
            raise InputError(f"query failed: {exc}", self.location) from None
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

    def update(self, sparql: str) -> None:
        if not self._write or self._store is None:
            raise RuntimeError("knowledge base opened read-only")
        try:
            self._store.update(sparql)
        except SyntaxError as exc:
            raise InputError(f"SPARQL update syntax error: {exc}") from None
        except OSError as exc:
            raise InputError(f"update failed: {exc}", self.location) from None

    def dump(self, fmt: str) -> bytes:
        if self._store is None:
            return b""
        if fmt in QUAD_FORMATS:
            return self._store.dump(format=_OX_FORMATS[fmt]())
        return _serialize_union(self._store, fmt)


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
    and /repositories/X/statements). Named graphs are always addressed explicitly, so the
    server need not offer a union default graph.
    """

    def __init__(self, url: str, timeout: float = 30.0):
        parsed = urllib.parse.urlparse(url)
        if parsed.scheme not in ("http", "https") or not parsed.netloc:
            raise InputError(f"not an http(s) URL: {url!r}", "--endpoint")
        base = url.rstrip("/")
        for suffix in ("/query", "/sparql", "/update"):
            if base.endswith(suffix):
                base = base[: -len(suffix)]
        self.query_url = os.environ.get("ASSEMPLANNER_ENDPOINT_QUERY") or base + "/query"
        self.update_url = os.environ.get("ASSEMPLANNER_ENDPOINT_UPDATE") or base + "/update"
        self.location = base
        self.timeout = timeout

    def _post(self, url: str, body: str, content_type: str, accept: str) -> bytes:
        req = urllib.request.Request(
            url, data=body.encode("utf-8"), method="POST", headers={"Content-Type": content_type, "Accept": accept}
        )
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as resp:
                return resp.read()
        except urllib.error.HTTPError as exc:
            detail = exc.read().decode("utf-8", "replace").strip().splitlines()
            msg = detail[0][:300] if detail else exc.reason
            if exc.code == 400:
                raise InputError(f"the SPARQL server rejected the request: {msg}", url) from None
            raise ExternalError(f"the SPARQL server answered HTTP {exc.code}: {msg}", url) from None
        except (urllib.error.URLError, OSError) as exc:
            reason = getattr(exc, "reason", exc)
            raise ExternalError(f"cannot reach the SPARQL server: {reason}", url) from None

    def query(self, sparql: str, *, union: bool = True) -> QueryResult:
        accept = "application/sparql-results+json, application/n-triples;q=0.9"
        data = self._post(self.query_url, sparql, "application/sparql-query", accept)
        text = data.decode("utf-8")
        stripped = text.lstrip()
        if stripped.startswith("{"):
            doc = json.loads(text)
            if "boolean" in doc:
                return QueryResult("ask", boolean=bool(doc["boolean"]))
            variables = doc.get("head", {}).get("vars", [])
            rows = [{k: Term.from_json(t) for k, t in b.items()} for b in doc["results"]["bindings"]]
            return QueryResult("select", variables=variables, rows=rows)
        import pyoxigraph as ox

        triples = [
            (_from_ox(t.subject), _from_ox(t.predicate), _from_ox(t.object))
            for t in ox.parse(data, format=ox.RdfFormat.N_TRIPLES)
        ]
        return QueryResult("graph", triples=triples)

    def update(self, sparql: str) -> None:
        self._post(self.update_url, sparql, "application/sparql-update", "*/*")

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


def open_knowledge_base(
    kb_dir: Optional[Path] = None,
    endpoint: Optional[str] = None,
    write: bool = False,
    progress: Optional[Callable[[str], None]] = None,
) -> KnowledgeBase:
    """The knowledge base the options name.

    - `endpoint` (or $ASSEMPLANNER_ENDPOINT): a remote SPARQL 1.1 server.
    - `kb_dir` (or $ASSEMPLANNER_KB): a folder; its store is `kb_dir/store`. Opened for reading
      before anything was ingested, the folder's documents are ingested first.
    - neither: the packaged default knowledge base, whose store lives under
      $ASSEMPLANNER_HOME (default ~/.local/share/assemplanner/default-kb) and is kept in step
      with the packaged documents.
    """
    endpoint = endpoint or os.environ.get("ASSEMPLANNER_ENDPOINT") or None
    if endpoint:
        return RemoteKnowledgeBase(endpoint)
    if kb_dir is None and os.environ.get("ASSEMPLANNER_KB"):
        kb_dir = Path(os.environ["ASSEMPLANNER_KB"])
    if kb_dir is not None:
        kb_dir = Path(kb_dir)
        if kb_dir.exists() and not kb_dir.is_dir():
            raise InputError("the knowledge base must be a folder", str(kb_dir))
        if not write and not (kb_dir / STORE_DIRNAME / "CURRENT").exists() and kb_dir.is_dir():
            seed = [p for p in sorted(kb_dir.iterdir()) if _is_document(p)]
            if seed:
                _seed(LocalKnowledgeBase(kb_dir, write=True), seed, progress)
        return LocalKnowledgeBase(kb_dir, write=write)
    folder = default_home() / "default-kb"
    docs = packaged_kb_documents()
    kb = LocalKnowledgeBase(folder, write=write)
    if not write:
        known = {name: sha for name, (sha, _reader) in kb.fingerprints().items()}
        stale = [p for p in docs if known.get(p.name) != hashlib.sha256(p.read_bytes()).hexdigest()]
        if stale:
            kb.close()
            _seed(LocalKnowledgeBase(folder, write=True), stale, progress)
            kb = LocalKnowledgeBase(folder, write=False)
    return kb


def _is_document(path: Path) -> bool:
    from assemplanner.knowledge.readers import SUFFIXES

    return path.is_file() and not path.name.startswith(".") and path.suffix.lower() in SUFFIXES and path.name.lower() != "readme.md"


def _seed(kb: LocalKnowledgeBase, paths: Iterable[Path], progress: Optional[Callable[[str], None]]) -> None:
    from assemplanner.knowledge.ingest import ingest_paths

    with kb:
        results = ingest_paths(kb, list(paths))
    failed = [r for r in results if r.status == "failed"]
    if failed:
        raise InputError(f"the knowledge base's own document does not load: {failed[0].error}", failed[0].path)
