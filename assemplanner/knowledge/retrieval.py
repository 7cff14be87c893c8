"""Two-layer retrieval over the knowledge graph (paper §3.3, eq. 5-6).

1. Vector layer (eq. 5): every product, step, part and tool becomes a short text; texts and
   the question are embedded and the top-k by cosine similarity are the hits. The embedded
   default is a hashed character n-gram TF-IDF in numpy (sparse, 2^20 buckets; n = 3..5 on
   word-padded text plus whole-word features), which matches part numbers such as "p44" and
   operation names with typos or inflections well. With an embedding model
   (`embedding_model`, through assemplanner.llm.LLMClient.embed) dense vectors are added and
   the two cosines averaged.
2. Graph layer (eq. 6): the hits are expanded by their one-hop neighbours with SPARQL (the
   triples in which a hit is subject or object, plus the part usages of a step), giving a
   subgraph whose triples carry their source document and line; `format_context` turns it
   into numbered lines an LLM can cite.

The index lives beside the store (`<kb>/store.index/`; for a remote endpoint under
$ASSEMPLANNER_HOME/indexes/) and is rebuilt when the document set changes: its fingerprint
is the sha256 of the documents' names and sha256 sums (`KnowledgeBase.fingerprints()`).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import tempfile
import zlib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Optional

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.store import KnowledgeBase

INDEX_VERSION = 1
BUCKETS = 1 << 20
NGRAMS = (3, 4, 5)
WORD_WEIGHT = 2.0  # a whole word (or part number) counts more than one of its n-grams
P = v.SPARQL_PREFIXES

ITEM_QUERIES = {
    "products": P + """SELECT ?g ?p ?pid ?kind ?title ?line WHERE {
  GRAPH ?g { ?p a ap:Product ; ap:productId ?pid .
    OPTIONAL { ?p ap:productKind ?kind } OPTIONAL { ?p dcterms:title ?title } OPTIONAL { ?p ap:sourceLine ?line } } }""",
    "steps": P + """SELECT ?g ?s ?pid ?kind ?index ?op ?desc ?line WHERE {
  GRAPH ?g { ?p ap:productId ?pid ; ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op .
    OPTIONAL { ?p ap:productKind ?kind } OPTIONAL { ?s dcterms:description ?desc } OPTIONAL { ?s ap:sourceLine ?line } } }""",
    "step_parts": P + """SELECT ?g ?s ?name ?pn WHERE {
  GRAPH ?g { ?s ap:hasPartUsage ?u . ?u ap:partName ?name . OPTIONAL { ?u ap:part ?part . ?part ap:partNumber ?pn } } }""",
    "step_tools": P + """SELECT ?g ?s ?label WHERE { GRAPH ?g { ?s ap:usesTool ?t . ?t rdfs:label ?label } }""",
    "parts": P + """SELECT ?g ?part ?pn ?name WHERE { GRAPH ?g { ?part a ap:Part ; ap:partNumber ?pn . OPTIONAL { ?part rdfs:label ?name } } }""",
    "tools": P + """SELECT ?g ?t ?label WHERE { GRAPH ?g { ?t a ap:Tool ; rdfs:label ?label } }""",
}

# One hop around each hit: what it says, what points at it, and a step's part usages
# (a usage is the edge "step uses part" with its attributes: name, quantity, role).
EXPAND_QUERY = P + """SELECT ?g ?hit ?s ?p ?o WHERE {
  VALUES ?hit { %s }
  GRAPH ?g {
    { ?hit ?p ?o . BIND(?hit AS ?s) }
    UNION { ?s ?p ?hit . BIND(?hit AS ?o) }
    UNION { ?hit ap:hasPartUsage ?s . ?s ?p ?o }
  }
}"""

_SKIP_PREDICATES = {v.RDF + "type", v.PROV + "wasDerivedFrom", v.NS + "stepOf", v.NS + "usageIndex", v.NS + "precedenceSource"}


@dataclass
class Item:
    iri: str
    kind: str  # product | step | part | tool
    text: str
    document: Optional[str] = None
    line: Optional[int] = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Hit:
    item: Item
    score: float

    def to_dict(self) -> dict[str, Any]:
        return {**self.item.to_dict(), "score": round(float(self.score), 4)}


@dataclass
class Triple:
    subject: str
    predicate: str  # compact (ap:operationName) where a prefix is known
    object: str
    document: Optional[str] = None
    line: Optional[int] = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class RetrievalResult:
    question: str
    hits: list[Hit]
    triples: list[Triple]
    method: str
    index: dict[str, Any] = field(default_factory=dict)
    queries: list[tuple[str, dict, int]] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {
            "method": self.method,
            "index": self.index,
            "hits": [h.to_dict() for h in self.hits],
            "subgraph": [t.to_dict() for t in self.triples],
        }

    def context(self, limit: int = 80) -> list[str]:
        return format_context(self, limit)


def format_context(result: RetrievalResult, limit: int = 80) -> list[str]:
    """Numbered context lines: the hits' texts, then the subgraph triples, each with its source."""
    lines = []
    for h in result.hits:
        lines.append(f"{h.item.kind} {short_iri(h.item.iri)}: {h.item.text}{source_note(h.item.document, h.item.line)}")
    for t in result.triples:
        lines.append(f"{short_iri(t.subject)} {t.predicate} {short_iri(t.object)}{source_note(t.document, t.line)}")
    return [f"[{i}] {line}" for i, line in enumerate(lines[:limit], start=1)]


def source_note(document: Optional[str], line: Optional[int]) -> str:
    if not document:
        return ""
    return f" ({document}:{line})" if line else f" ({document})"


def short_iri(iri: str) -> str:
    return iri[len(v.ID):] if iri.startswith(v.ID) else iri


# ---------------------------------------------------------------------------- the vectorizer


def normalise(text: str) -> str:
    return " ".join(re.sub(r"[^0-9a-z]+", " ", text.lower()).split())


def features(text: str) -> dict[int, float]:
    """Hashed features of a text: char n-grams of each word padded with spaces, and whole words."""
    out: dict[int, float] = {}
    for word in normalise(text).split():
        key = zlib.crc32(b"w:" + word.encode()) % BUCKETS
        out[key] = out.get(key, 0.0) + WORD_WEIGHT
        padded = f" {word} "
        for n in NGRAMS:
            for i in range(len(padded) - n + 1):
                key = zlib.crc32(padded[i : i + n].encode()) % BUCKETS
                out[key] = out.get(key, 0.0) + 1.0
    return out


class SparseIndex:
    """TF-IDF rows (CSR) with a column-major copy for fast scoring of a short query."""

    def __init__(self, indptr, indices, data, idf_keys, idf_vals, n_rows: int):
        import numpy as np

        self.indptr, self.indices, self.data = indptr, indices, data
        self.idf = dict(zip(idf_keys.tolist(), idf_vals.tolist()))
        self.n_rows = n_rows
        rows = np.repeat(np.arange(n_rows, dtype=np.int32), np.diff(indptr))
        order = np.argsort(indices, kind="stable")
        self._col_keys = indices[order]
        self._col_rows = rows[order]
        self._col_vals = data[order]

    @classmethod
    def build(cls, texts: list[str]) -> "SparseIndex":
        import numpy as np

        feats = [features(t) for t in texts]
        df: dict[int, int] = {}
        for f in feats:
            for k in f:
                df[k] = df.get(k, 0) + 1
        n = len(texts)
        idf = {k: float(np.log((1 + n) / (1 + d)) + 1.0) for k, d in df.items()}
        indptr = [0]
        indices: list[int] = []
        data: list[float] = []
        for f in feats:
            keys = sorted(f)
            vals = np.array([(1.0 + np.log(f[k])) * idf[k] for k in keys], dtype=np.float32)
            norm = float(np.linalg.norm(vals)) or 1.0
            indices.extend(keys)
            data.extend((vals / norm).tolist())
            indptr.append(len(indices))
        keys = np.array(sorted(idf), dtype=np.int64)
        return cls(
            np.array(indptr, dtype=np.int64),
            np.array(indices, dtype=np.int64),
            np.array(data, dtype=np.float32),
            keys,
            np.array([idf[k] for k in keys.tolist()], dtype=np.float32),
            n,
        )

    def arrays(self) -> dict[str, Any]:
        import numpy as np

        keys = np.array(sorted(self.idf), dtype=np.int64)
        return {
            "indptr": self.indptr,
            "indices": self.indices,
            "data": self.data,
            "idf_keys": keys,
            "idf_vals": np.array([self.idf[k] for k in keys.tolist()], dtype=np.float32),
        }

    def scores(self, text: str):
        import numpy as np

        q = features(text)
        weights = {k: (1.0 + np.log(c)) * self.idf[k] for k, c in q.items() if k in self.idf}
        out = np.zeros(self.n_rows, dtype=np.float32)
        if not weights:
            return out
        norm = float(np.sqrt(sum(w * w for w in weights.values()))) or 1.0
        keys = np.array(sorted(weights), dtype=np.int64)
        lo = np.searchsorted(self._col_keys, keys, side="left")
        hi = np.searchsorted(self._col_keys, keys, side="right")
        for k, a, b in zip(keys.tolist(), lo.tolist(), hi.tolist()):
            if b > a:
                out[self._col_rows[a:b]] += self._col_vals[a:b] * (weights[k] / norm)
        return out


# ---------------------------------------------------------------------------- the retriever


class Retriever:
    """The two-layer retriever of one knowledge base (index built lazily, kept on disk)."""

    def __init__(
        self,
        kb: KnowledgeBase,
        *,
        index_dir: Optional[Path] = None,
        embedding_model: Optional[str] = None,
        embedding_client: Any = None,
    ):
        self.kb = kb
        self.index_dir = Path(index_dir) if index_dir else default_index_dir(kb)
        self.embedding_model = embedding_model or (getattr(embedding_client, "model", None) if embedding_client else None)
        self._embedding_client = embedding_client
        self.items: list[Item] = []
        self._sparse: Optional[SparseIndex] = None
        self._dense = None
        self.fingerprint = ""
        self.rebuilt = False

    # -- index life cycle

    def document_fingerprint(self) -> str:
        """sha256 of the documents' (name, sha256) pairs (`KnowledgeBase.fingerprints`)."""
        docs = sorted((name, sha) for name, (sha, _reader) in self.kb.fingerprints().items())
        return hashlib.sha256(json.dumps(docs).encode()).hexdigest()

    def ensure(self) -> None:
        fingerprint = self.document_fingerprint()
        if self._sparse is not None and fingerprint == self.fingerprint:
            return
        if self._load(fingerprint):
            return
        self._build(fingerprint)

    def _meta_path(self) -> Optional[Path]:
        return self.index_dir / "meta.json" if self.index_dir else None

    def _load(self, fingerprint: str) -> bool:
        import numpy as np

        meta_path = self._meta_path()
        if meta_path is None or not meta_path.exists():
            return False
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            if (
                meta.get("version") != INDEX_VERSION
                or meta.get("fingerprint") != fingerprint
                or meta.get("embedding_model") != self.embedding_model
            ):
                return False
            with np.load(self.index_dir / meta["arrays"]) as arrays:
                sparse = SparseIndex(
                    arrays["indptr"], arrays["indices"], arrays["data"], arrays["idf_keys"], arrays["idf_vals"], len(meta["items"])
                )
                dense = arrays["dense"] if "dense" in arrays.files else None
        except (OSError, ValueError, KeyError):
            return False  # a damaged or half-written index is rebuilt, never trusted
        self.items = [Item(**it) for it in meta["items"]]
        self._sparse, self._dense = sparse, dense
        self.fingerprint = fingerprint
        self.rebuilt = False
        return True

    def _build(self, fingerprint: str) -> None:
        import numpy as np

        self.items = collect_items(self.kb)
        texts = [it.text for it in self.items]
        self._sparse = SparseIndex.build(texts)
        self._dense = None
        if self.embedding_model and texts:
            vectors = self._embed(texts)
            norms = np.linalg.norm(vectors, axis=1, keepdims=True)
            norms[norms == 0] = 1.0
            self._dense = (vectors / norms).astype(np.float32)
        self.fingerprint = fingerprint
        self.rebuilt = True
        self._save()

    def _save(self) -> None:
        import numpy as np

        if self.index_dir is None or self._sparse is None:
            return
        arrays = self._sparse.arrays()
        if self._dense is not None:
            arrays["dense"] = self._dense
        name = f"index-{self.fingerprint[:16]}.npz"
        meta = {
            "version": INDEX_VERSION,
            "fingerprint": self.fingerprint,
            "embedding_model": self.embedding_model,
            "buckets": BUCKETS,
            "ngrams": list(NGRAMS),
            "arrays": name,
            "items": [it.to_dict() for it in self.items],
        }
        try:
            self.index_dir.mkdir(parents=True, exist_ok=True)
            # Arrays first, then the meta that points at them, each renamed into place: a
            # reader sees the old index or the new one, never half of one.
            fd, tmp = tempfile.mkstemp(dir=self.index_dir, suffix=".npz.tmp")
            with os.fdopen(fd, "wb") as fh:
                np.savez(fh, **arrays)
            os.replace(tmp, self.index_dir / name)
            fd, tmp = tempfile.mkstemp(dir=self.index_dir, suffix=".json.tmp")
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(meta, fh)
            os.replace(tmp, self.index_dir / "meta.json")
            for old in self.index_dir.glob("index-*.npz"):
                if old.name != name:
                    old.unlink(missing_ok=True)
        except OSError:
            pass  # a read-only place: the index simply lives in memory for this run

    def _embed(self, texts: list[str]):
        import numpy as np

        client = self._embedding_client
        if client is None:
            from assemplanner.llm import client_from_env

            # The same configuration as the chat model ($ASSEMPLANNER_API_BASE, key, cache).
            client = self._embedding_client = client_from_env(self.embedding_model)
        return np.asarray(client.embed(texts), dtype=np.float32)

    # -- querying

    def search(self, question: str, k: int = 6) -> list[Hit]:
        import numpy as np

        self.ensure()
        if not self.items or self._sparse is None:
            return []
        scores = self._sparse.scores(question)
        if self._dense is not None:
            q = self._embed([question])[0]
            norm = float(np.linalg.norm(q)) or 1.0
            scores = 0.5 * scores + 0.5 * (self._dense @ (q / norm))
        k = min(k, len(self.items))
        top = np.argsort(-scores, kind="stable")[:k]
        return [Hit(self.items[i], float(scores[i])) for i in top.tolist() if scores[i] > 0]

    def expand(self, hits: list[Hit]) -> tuple[list[Triple], list[tuple[str, dict, int]]]:
        """The one-hop subgraph of the hits, with each triple's document and source line."""
        from assemplanner.knowledge.rdf import iri

        if not hits:
            return [], []
        # The hits' IRIs come from the index (the store's own nodes), never from user text;
        # rdf.iri still refuses anything that is not a plain IRI.
        values = " ".join(iri(h.item.iri) for h in hits)
        sparql = EXPAND_QUERY % values
        rows = self.kb.select(sparql)
        lines: dict[str, int] = {}
        usage_step: dict[str, str] = {}
        for r in rows:
            if r["p"].value == v.NS + "sourceLine":
                lines[r["s"].value] = int(r["o"].value)
            if r["p"].value == v.NS + "hasPartUsage":
                usage_step[r["o"].value] = r["s"].value
        out: list[Triple] = []
        seen = set()
        for r in rows:
            pred = r["p"].value
            if pred in _SKIP_PREDICATES:
                continue
            s, o = r["s"].value, r["o"].value
            key = (s, pred, o, r["g"].value)
            if key in seen:
                continue
            seen.add(key)
            line = lines.get(s) or lines.get(usage_step.get(s, "")) or (lines.get(o) if r["o"].kind == "uri" else None)
            if r["o"].kind == "uri" and o.startswith(v.NS):
                o = _compact(o)  # ap:BasePart reads better than its IRI; data IRIs stay whole
            out.append(Triple(s, _compact(pred), o, v.document_name_from_graph(r["g"].value), line))
        return out, [(sparql, {}, len(rows))]

    def retrieve(self, question: str, k: int = 6, seeds: Optional[list[str]] = None) -> RetrievalResult:
        """Vector hits, after `seeds` (IRIs the question was already resolved to, scored 1.0), and their subgraph."""
        hits: list[Hit] = []
        if seeds:
            self.ensure()
            by_iri = {it.iri: it for it in self.items}
            hits = [Hit(by_iri[s], 1.0) for s in dict.fromkeys(seeds) if s in by_iri]
        taken = {h.item.iri for h in hits}
        hits += [h for h in self.search(question, k + len(taken)) if h.item.iri not in taken][: max(0, k - len(hits))]
        triples, queries = self.expand(hits)
        method = "tfidf+dense" if self._dense is not None else "tfidf"
        info = {
            "location": str(self.index_dir) if self.index_dir else None,
            "items": len(self.items),
            "rebuilt": self.rebuilt,
            "embedding_model": self.embedding_model,
        }
        return RetrievalResult(question, hits, triples, method, info, queries)


def default_index_dir(kb: KnowledgeBase) -> Optional[Path]:
    """Beside a local store (`<folder>/store.index`); under $ASSEMPLANNER_HOME/indexes for an endpoint."""
    store_dir = getattr(kb, "store_dir", None)
    if store_dir is not None:
        store_dir = Path(store_dir)
        return store_dir.with_name(store_dir.name + ".index")
    from assemplanner.knowledge.store import default_home

    key = hashlib.sha256(kb.location.encode()).hexdigest()[:16]
    return default_home() / "indexes" / key


def collect_items(kb: KnowledgeBase) -> list[Item]:
    """The texts the vector layer indexes: products, steps (with their parts and tools), parts, tools."""
    rows = {name: kb.select(q) for name, q in ITEM_QUERIES.items()}
    doc = lambda r: v.document_name_from_graph(r["g"].value)  # noqa: E731
    val = lambda r, k: r[k].value if r.get(k) else None  # noqa: E731
    items: dict[str, Item] = {}

    step_parts: dict[str, list[str]] = {}
    for r in rows["step_parts"]:
        label = r["name"].value + (f" {r['pn'].value}" if r.get("pn") else "")
        step_parts.setdefault(r["s"].value, []).append(label)
    step_tools: dict[str, list[str]] = {}
    for r in rows["step_tools"]:
        step_tools.setdefault(r["s"].value, []).append(r["label"].value)

    steps_of: dict[str, list[str]] = {}
    for r in sorted(rows["steps"], key=lambda r: (r["pid"].value, int(r["index"].value))):
        s = r["s"].value
        if s in items:
            continue
        kind = val(r, "kind") or "product"
        pid, index, op = r["pid"].value, int(r["index"].value), r["op"].value
        text = f"{kind} {pid} step {index} {op}"
        if val(r, "desc"):
            text += f": {r['desc'].value}"
        if step_parts.get(s):
            text += " | parts: " + ", ".join(dict.fromkeys(step_parts[s]))
        if step_tools.get(s):
            text += " | tools: " + ", ".join(dict.fromkeys(step_tools[s]))
        line = int(r["line"].value) if r.get("line") else None
        items[s] = Item(s, "step", text, doc(r), line)
        steps_of.setdefault(pid, []).append(op)
    for r in rows["products"]:
        p = r["p"].value
        if p in items:
            continue
        pid = r["pid"].value
        kind = val(r, "kind") or "product"
        text = f"{kind} {pid}" + (f" ({r['title'].value})" if val(r, "title") else "")
        if steps_of.get(pid):
            text += ": " + "; ".join(steps_of[pid])
        items[p] = Item(p, "product", text, doc(r), int(r["line"].value) if r.get("line") else None)
    names: dict[str, list[str]] = {}
    for r in rows["parts"]:
        part = r["part"].value
        names.setdefault(part, [])
        if val(r, "name") and r["name"].value not in names[part]:
            names[part].append(r["name"].value)
        if part not in items:
            items[part] = Item(part, "part", "", doc(r))
    for part, ns in names.items():
        pn = next((r["pn"].value for r in rows["parts"] if r["part"].value == part), "")
        items[part].text = f"part {pn}" + (f": {', '.join(ns)}" if ns else "")
    for r in rows["tools"]:
        t = r["t"].value
        if t not in items:
            items[t] = Item(t, "tool", f"tool {r['label'].value}", doc(r))
    return list(items.values())


def _compact(iri: str) -> str:
    for prefix, ns in v.PREFIXES.items():
        if iri.startswith(ns):
            return f"{prefix}:{iri[len(ns):]}"
    return iri
