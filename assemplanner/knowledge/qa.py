"""KnowledgeAgent question answering, grounded in the knowledge graph (paper §3.3).

The embedded engine (no model) understands a question (qa_parse.py), resolves its product
and step against the store, and compiles it into SPARQL over the documented vocabulary
(vocab.ttl). Every user-derived value reaches a query through `KnowledgeBase.select`
bindings (an escaped VALUES block), never by formatting text into the query, so a question
crafted as SPARQL injection is at most a strange literal, or an unanswerable question.

The answer is a sentence plus the structure behind it: the resolved entities, the SPARQL
that was run, and the evidence triples with their source document and line. When the
knowledge base cannot answer (unknown product, a step past the end, a role the document
does not state) the answer says so plainly and names no part.

With a model (`model=`, any litellm model string) the retrieved context — the two-layer
retrieval of retrieval.py (vector hits, then their one-hop subgraph, paper §3.3 eq. 5-6)
plus the embedded engine's own evidence — goes to the LLM with a grounded prompt
(qa_llm.py); the answer cites the context lines it used.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa_parse import ROLE_NAMES, Catalog, Parsed, parse
from assemplanner.knowledge.store import KnowledgeBase, Term, bind

PART_ID = re.compile(r"\bp\d+\b", re.IGNORECASE)
P = v.SPARQL_PREFIXES

# ---------------------------------------------------------------------------- SPARQL

CATALOG_QUERY = P + """SELECT ?p ?pid ?kind ?g WHERE {
  GRAPH ?g { ?p a ap:Product ; ap:productId ?pid . OPTIONAL { ?p ap:productKind ?kind } }
} ORDER BY ?g"""

OUTLINE_QUERY = P + """SELECT ?s ?p2 ?o ?g WHERE {
  GRAPH ?g { ?p ap:hasStep ?s . ?s ?p2 ?o .
    FILTER(?p2 IN (ap:stepIndex, ap:operationName, ap:operationCode, ap:operationType, ap:sourceLine)) }
}"""

# One step and its one-hop neighbourhood (usages, their part numbers, tools) as triples:
# the rows are the evidence. OPTIONAL-free on purpose: Oxigraph evaluates this shape in
# about a millisecond, an OPTIONAL-heavy SELECT of the same facts ten times slower.
_SUBGRAPH = """
    { ?s ?p ?o . BIND(?s AS ?x) }
    UNION { ?s ap:hasPartUsage ?x . ?x ?p ?o }
    UNION { ?s ap:hasPartUsage ?u . ?u ap:part ?x . ?x ap:partNumber ?o . BIND(ap:partNumber AS ?p) }
    UNION { ?s ap:usesTool ?x . ?x rdfs:label ?o . BIND(rdfs:label AS ?p) }"""
STEP_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {" + _SUBGRAPH + "\n  }\n}"
NEXT_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?cur ap:nextStep ?s ." + _SUBGRAPH + "\n  }\n}"
PRED_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?cur ap:predecessor ?s ." + _SUBGRAPH + "\n  }\n}"

PROCESS_QUERY = P + """SELECT ?s ?index ?op ?line ?pn WHERE {
  GRAPH ?g {
    ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op .
    { ?s ap:sourceLine ?line } UNION { ?s ap:hasPartUsage ?u . ?u ap:part ?part . ?part ap:partNumber ?pn }
  }
} ORDER BY ?index"""

COUNT_QUERY = P + """SELECT (COUNT(DISTINCT ?s) AS ?n) WHERE { GRAPH ?g { ?prod ap:hasStep ?s } }"""

TIMES_QUERY = P + """SELECT ?s ?index ?op ?dur WHERE {
  GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op ; ap:duration ?dur }
} ORDER BY ?index"""

_FEATURE_HEAD = P + "SELECT ?pid ?s ?index ?op ?how ?text ?g WHERE {\n  GRAPH ?g {\n    ?prod ap:productId ?pid ; ap:hasStep ?s .\n    ?s ap:stepIndex ?index ; ap:operationName ?op .\n"

TOOLISH = {
    "tool", "tooling", "screwdriver", "press", "gauge", "fixture", "tester", "wrench", "hammer", "iron", "plate",
    "punch", "device", "equipment", "gun", "jig", "post", "base", "head", "driver", "machine", "wire", "meter",
}


def feature_query(n_words: int, with_type: bool) -> str:
    """The SPARQL for 'does X require Y' / 'which products require Y'.

    Structure depends only on how many words the feature has; the words themselves are
    bound as ?w1..?wn. The store filters coarsely (each word's stem is a substring of the
    text); the engine then keeps only texts where the words occur as a phrase
    (`_phrase_pattern`). The FILTER sits in the outer group because that is where the
    VALUES block binds the words (a FILTER inside GRAPH {} would not see them); REGEX with
    a bound pattern is avoided because it is recompiled for every row.
    """
    match = " && ".join(f"CONTAINS(LCASE(?text), ?w{i})" for i in range(1, n_words + 1)) or "false"
    branches = []
    if with_type:
        branches.append('{ ?s ap:operationType ?wtype . BIND("operation type" AS ?how) }')
    branches += [
        '{ ?s ap:operationName ?text . BIND("operation" AS ?how) }',
        '{ ?s dcterms:description ?text . BIND("description" AS ?how) }',
        '{ ?s ap:usesTool ?t . ?t rdfs:label ?text . BIND("tool" AS ?how) }',
        '{ ?s ap:hasPartUsage ?u . ?u ap:partName ?text . BIND("part" AS ?how) }',
    ]
    return (
        _FEATURE_HEAD
        + "    "
        + "\n    UNION ".join(branches)
        + "\n  }\n"
        + f'  FILTER(?how = "operation type" || ({match}))\n}} ORDER BY ?g ?pid ?index'
    )


# ---------------------------------------------------------------------------- results


@dataclass
class Evidence:
    subject: str
    predicate: str
    object: str
    document: Optional[str] = None
    line: Optional[int] = None

    def to_dict(self) -> dict[str, Any]:
        d = {"subject": self.subject, "predicate": self.predicate, "object": self.object}
        if self.document:
            d["document"] = self.document
        if self.line is not None:
            d["line"] = self.line
        return d


@dataclass
class QueryRun:
    sparql: str  # the template
    bindings: dict[str, Any]
    rows: int = 0

    def text(self) -> str:
        return bind(self.sparql, self.bindings)

    def to_dict(self) -> dict[str, Any]:
        return {"sparql": self.text(), "rows": self.rows}


@dataclass
class Answer:
    question: str
    text: str
    answerable: bool
    intent: str
    entities: dict[str, Any] = field(default_factory=dict)
    queries: list[QueryRun] = field(default_factory=list)
    evidence: list[Evidence] = field(default_factory=list)
    retrieval: Optional[dict[str, Any]] = None
    engine: str = "embedded"
    model: Optional[str] = None
    notes: list[str] = field(default_factory=list)
    elapsed_ms: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "question": self.question,
            "answer": self.text,
            "answerable": self.answerable,
            "intent": self.intent,
            "engine": self.engine,
            "entities": self.entities,
            "sparql": [q.to_dict() for q in self.queries],
            "evidence": [e.to_dict() for e in self.evidence],
        }
        if self.model:
            d["model"] = self.model
        if self.retrieval is not None:
            d["retrieval"] = self.retrieval
        if self.notes:
            d["notes"] = self.notes
        d["elapsed_ms"] = round(self.elapsed_ms, 3)
        return d


@dataclass
class _Usage:
    index: int
    name: str
    number: Optional[str] = None
    quantity: Optional[float] = None
    role: Optional[str] = None
    previous: bool = False

    def label(self) -> str:
        qty = ""
        if self.quantity is not None and self.quantity != 1:
            q = self.quantity
            qty = f"{int(q) if float(q).is_integer() else q} "
        if self.previous:
            return "the previous step assembly"
        if self.number:
            return f"{qty}{self.name} {self.number}" if self.name.lower() != self.number.lower() else f"{qty}{self.number}"
        return f"the {qty}{self.name}"


@dataclass
class _StepData:
    iri: str
    index: int = 0
    operation: str = ""
    description: str = ""
    code: Optional[str] = None
    op_type: Optional[str] = None
    duration: Optional[float] = None
    line: Optional[int] = None
    text: str = ""
    document: Optional[str] = None
    usages: list[_Usage] = field(default_factory=list)
    tools: list[str] = field(default_factory=list)
    triples: list[tuple[str, str, str]] = field(default_factory=list)


@dataclass
class _Product:
    id: str
    kind: str
    iri: str
    graph: str

    @property
    def label(self) -> str:
        return f"{self.kind} {self.id}" if self.kind and self.kind != "product" else f"product {self.id}"


@dataclass
class _OutlineStep:
    iri: str
    index: int
    operation: str = ""
    code: Optional[str] = None
    op_type: Optional[str] = None
    line: Optional[int] = None


class _Unanswerable(Exception):
    answerable = False

    def __init__(self, text: str):
        super().__init__(text)
        self.text = text


class _NoSuchNeighbour(_Unanswerable):
    """'There is no next step': a definite answer from the graph, not a gap in it."""

    answerable = True


# ---------------------------------------------------------------------------- the engine


class QAEngine:
    """Answers questions from one open knowledge base. Caches the catalog and product outlines.

    `model` (a litellm model string) or `client` (an assemplanner.llm.LLMClient) switches on
    the LLM path; `embedding_model` gives the retrieval layer dense vectors.
    """

    def __init__(
        self,
        kb: KnowledgeBase,
        *,
        model: Optional[str] = None,
        client: Any = None,
        embedding_model: Optional[str] = None,
        embedding_client: Any = None,
        index_dir: Any = None,
    ):
        self.kb = kb
        self.model = model
        self._client = client
        self.embedding_model = embedding_model
        self._embedding_client = embedding_client
        self._index_dir = index_dir
        self._catalog: Optional[dict[str, _Product]] = None
        self._outlines: dict[str, list[_OutlineStep]] = {}
        self._retriever = None

    # -- public

    def ask(self, question: str, *, explain: bool = False, use_model: bool = True) -> Answer:
        started = time.perf_counter()
        answer = self._embedded(question)
        if explain or (answer.intent == "unknown" and not (self.model or self._client)):
            self._attach_retrieval(answer)
        if use_model and (self.model or self._client):
            from assemplanner.knowledge.qa_llm import answer_with_model

            answer = answer_with_model(self, question, answer)
        answer.elapsed_ms = (time.perf_counter() - started) * 1000
        return answer

    def refresh(self) -> None:
        """Forget the cached catalog, outlines and index (after documents were ingested or removed)."""
        self._catalog = None
        self._outlines.clear()
        self._retriever = None

    def catalog(self) -> dict[str, _Product]:
        if self._catalog is None:
            products: dict[str, _Product] = {}
            for row in self.kb.select(CATALOG_QUERY):
                pid = row["pid"].value
                if pid in products:
                    continue  # the same product in two documents: the first graph answers
                kind = row["kind"].value if row.get("kind") else "product"
                products[pid] = _Product(pid, kind, row["p"].value, row["g"].value)
            self._catalog = products
        return self._catalog

    def retriever(self):
        if self._retriever is None:
            from assemplanner.knowledge.retrieval import Retriever

            self._retriever = Retriever(
                self.kb,
                index_dir=self._index_dir,
                embedding_model=self.embedding_model,
                embedding_client=self._embedding_client,
            )
        return self._retriever

    def llm_client(self):
        if self._client is None and self.model:
            from assemplanner.llm import client_from_env

            self._client = client_from_env(self.model)
        return self._client

    # -- the embedded path

    def _embedded(self, question: str) -> Answer:
        catalog = self.catalog()
        parsed = parse(question, Catalog({pid: p.kind for pid, p in catalog.items()}))
        answer = Answer(question=question, text="", answerable=False, intent=parsed.intent, entities=parsed.to_dict())
        answer.notes.extend(parsed.notes)
        try:
            handler = getattr(self, f"_do_{parsed.intent}")
            handler(parsed, answer)
        except _Unanswerable as exc:
            answer.text = exc.text
            answer.answerable = exc.answerable
        return answer

    def _select(self, answer: Answer, sparql: str, **bindings: Any) -> list[dict[str, Term]]:
        rows = self.kb.select(sparql, **bindings)
        answer.queries.append(QueryRun(sparql, bindings, len(rows)))
        return rows

    def _product(self, parsed: Parsed, answer: Answer) -> _Product:
        catalog = self.catalog()
        if parsed.product:
            product = catalog[parsed.product]
        elif parsed.unknown_product:
            raise _Unanswerable(f"{parsed.unknown_product} is not in the knowledge base.")
        elif len(catalog) == 1:
            product = next(iter(catalog.values()))
        elif not catalog:
            raise _Unanswerable("The knowledge base is empty: ingest process documents first (assemplanner kb ingest).")
        else:
            ids = sorted(catalog, key=_natural)
            some = ", ".join(ids[:6]) + (", ..." if len(ids) > 6 else "")
            raise _Unanswerable(
                f"The question names no product the knowledge base knows (it has {len(catalog)} products: {some})."
            )
        answer.entities["product"] = {"id": product.id, "kind": product.kind, "iri": product.iri}
        return product

    def _outline(self, product: _Product, answer: Answer) -> list[_OutlineStep]:
        if product.id not in self._outlines:
            steps: dict[str, _OutlineStep] = {}
            rows = self._select(answer, OUTLINE_QUERY, p=_node(product.iri))
            for row in rows:
                if row["g"].value != product.graph:
                    continue
                s = steps.setdefault(row["s"].value, _OutlineStep(row["s"].value, 0))
                pred, obj = row["p2"].value[len(v.NS):], row["o"]
                if pred == "stepIndex":
                    s.index = int(obj.value)
                elif pred == "operationName":
                    s.operation = obj.value
                elif pred == "operationCode":
                    s.code = obj.value
                elif pred == "operationType":
                    s.op_type = obj.value
                elif pred == "sourceLine":
                    s.line = int(obj.value)
            self._outlines[product.id] = sorted(steps.values(), key=lambda s: s.index)
        return self._outlines[product.id]

    def _resolve_step(self, parsed: Parsed, product: _Product, answer: Answer) -> _OutlineStep:
        ref = parsed.step
        outline = self._outline(product, answer)
        n = len(outline)
        if ref is None:
            raise _Unanswerable(f"The question does not say which step of {product.label} it means.")
        found: Optional[_OutlineStep] = None
        if ref.kind == "index":
            if ref.value < 1:
                raise _Unanswerable(f"Steps are numbered from 1; {product.label} has {n} steps.")
            found = next((s for s in outline if s.index == ref.value), None)
            if found is None:
                raise _Unanswerable(f"{_cap(product.label)} has only {n} step{'s' if n != 1 else ''}; there is no step {ref.value}.")
        elif ref.kind == "last":
            found = outline[-1]
        elif ref.kind == "penultimate":
            if n < 2:
                raise _Unanswerable(f"{_cap(product.label)} has only {n} step.")
            found = outline[-2]
        elif ref.kind == "code":
            want = _code_number(ref.value)
            found = next((s for s in outline if s.code and _code_number(s.code) == want), None)
            if found is None and not any(s.code for s in outline):
                # No operation codes in this document: "operation 3" can only mean the third.
                found = next((s for s in outline if s.index == want), None)
                if found is None:
                    raise _Unanswerable(
                        f"{_cap(product.label)} has only {n} step{'s' if n != 1 else ''} and its document gives no "
                        f"operation codes; there is no operation {want}."
                    )
                answer.notes.append(f"the document gives no operation codes; operation {want} is read as step {want}")
            elif found is None:
                raise _Unanswerable(f"{_cap(product.label)} has no operation {ref.value}.")
        elif ref.kind == "name":
            matches = _match_operation(ref.value, outline)
            if not matches:
                raise _Unanswerable(f"No step of {product.label} is called or described as \"{ref.value}\".")
            found = matches[0]
            if len(matches) > 1:
                others = ", ".join(str(s.index) for s in matches[1:])
                answer.notes.append(f'"{ref.value}" matches steps {found.index}, {others}; the first is used')
        assert found is not None
        answer.entities["step"] = {"index": found.index, "iri": found.iri, "operation": found.operation}
        return found

    def _targets(self, parsed: Parsed, product: _Product, answer: Answer) -> list[_StepData]:
        """The step(s) the question is about, after its relation (next / previous), with their subgraph."""
        base = self._resolve_step(parsed, product, answer)
        relation = parsed.step.relation if parsed.step else None
        if relation == "next":
            steps = self._subgraphs(answer, NEXT_QUERY, cur=_node(base.iri))
            if not steps:
                raise _NoSuchNeighbour(
                    f"There is no next step: step {base.index} ({base.operation}) is the last step of {product.label}."
                )
        elif relation == "previous":
            steps = self._subgraphs(answer, PRED_QUERY, cur=_node(base.iri))
            if not steps:
                first = base.index == self._outline(product, answer)[0].index
                raise _NoSuchNeighbour(
                    f"No step comes before step {base.index} ({base.operation}) of {product.label}: "
                    + ("it is the first step." if first else "the document gives it no predecessor.")
                )
        else:
            steps = self._subgraphs(answer, STEP_QUERY, s=_node(base.iri))
        if relation:
            answer.entities["target_steps"] = [{"index": s.index, "iri": s.iri, "operation": s.operation} for s in steps]
        for s in steps:
            answer.evidence.extend(_evidence(s))
        return steps

    def _subgraphs(self, answer: Answer, sparql: str, **bindings: Any) -> list[_StepData]:
        rows = self._select(answer, sparql, **bindings)
        steps: dict[str, _StepData] = {}
        usages: dict[str, dict[str, _Usage]] = {}
        part_numbers: dict[str, dict[str, str]] = {}
        usage_part: dict[str, dict[str, str]] = {}
        graph: dict[str, str] = {}
        for row in rows:
            s_iri = row["s"].value
            if s_iri in graph and graph[s_iri] != row["g"].value:
                continue
            graph[s_iri] = row["g"].value
            st = steps.setdefault(s_iri, _StepData(s_iri, document=v.document_name_from_graph(row["g"].value)))
            x, pred, obj = row["x"].value, row["p"].value, row["o"]
            local = pred[len(v.NS):] if pred.startswith(v.NS) else None
            if x == s_iri:
                if local == "stepIndex":
                    st.index = int(obj.value)
                elif local == "operationName":
                    st.operation = obj.value
                elif pred == v.DCTERMS + "description":
                    st.description = obj.value
                elif local == "operationCode":
                    st.code = obj.value
                elif local == "operationType":
                    st.op_type = obj.value
                elif local == "duration":
                    st.duration = float(obj.value)
                elif local == "sourceLine":
                    st.line = int(obj.value)
                elif local == "sourceText":
                    st.text = obj.value
                if local in ("stepIndex", "operationName", "operationCode", "duration", "sourceLine") or pred == v.DCTERMS + "description":
                    st.triples.append((x, pred, obj.value))
                continue
            if local == "partNumber":
                part_numbers.setdefault(s_iri, {})[x] = obj.value
                continue
            if pred == v.RDFS + "label":
                if obj.value not in st.tools:
                    st.tools.append(obj.value)
                    st.triples.append((s_iri, v.NS + "usesTool", obj.value))
                continue
            u = usages.setdefault(s_iri, {}).setdefault(x, _Usage(0, ""))
            if local == "usageIndex":
                u.index = int(obj.value)
            elif local == "partName":
                u.name = obj.value
            elif local == "quantity":
                u.quantity = float(obj.value)
            elif local == "role":
                u.role = v.ROLE_FROM_IRI.get(obj.value)
            elif local == "previousAssembly":
                u.previous = obj.value in ("true", "1")
            elif local == "part":
                usage_part.setdefault(s_iri, {})[x] = obj.value
            if local in ("partName", "quantity", "role", "previousAssembly"):
                st.triples.append((x, pred, obj.value))
        for s_iri, st in steps.items():
            for u_iri, u in usages.get(s_iri, {}).items():
                part = usage_part.get(s_iri, {}).get(u_iri)
                if part:
                    u.number = part_numbers.get(s_iri, {}).get(part)
                    if u.number:
                        st.triples.append((part, v.NS + "partNumber", u.number))
            st.usages = sorted(usages.get(s_iri, {}).values(), key=lambda u: u.index)
        return sorted(steps.values(), key=lambda s: s.index)

    # -- intents

    def _do_rejected(self, parsed: Parsed, answer: Answer) -> None:
        raise _Unanswerable(
            "This looks like a query or an update rather than a question about an assembly process, "
            "so it was not run; ask in words, e.g. \"What is step 1 of connector cm1?\"."
        )

    def _do_unknown(self, parsed: Parsed, answer: Answer) -> None:
        if parsed.unknown_product and not parsed.product:
            raise _Unanswerable(f"{parsed.unknown_product} is not in the knowledge base.")
        note = "" if (self.model or self._client) else " With --model, an LLM answers from the retrieved evidence."
        raise _Unanswerable(
            "The embedded engine could not interpret this question as one about a product's steps, parts, tools, roles, "
            f"times or operations; the closest facts in the knowledge base are listed as evidence.{note}"
        )

    def _do_step(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        steps = self._targets(parsed, product, answer)
        relation = parsed.step.relation if parsed.step else None
        base = answer.entities["step"]["index"]
        if relation == "next":
            st = steps[0]
            answer.text = _describe(st, product, f"The next step after step {base} of {product.label} is step {st.index},")
        elif relation == "previous" and len(steps) == 1:
            st = steps[0]
            if st.index == base - 1:
                lead = f"The step before step {base} of {product.label} is step {st.index},"
            else:  # an explicit precedence graph: the predecessor is not the line above
                lead = f"Step {base} of {product.label} comes after step {st.index},"
            answer.text = _describe(st, product, lead)
        elif relation == "previous":
            named = _join([f'step {st.index} "{st.operation}"' + (f" ({st.code})" if st.code else "") for st in steps])
            answer.text = f"Step {base} of {product.label} comes after {len(steps)} steps (its predecessors): {named}."
        else:
            answer.text = _describe(steps[0], product)
        answer.answerable = True

    def _do_parts(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        if parsed.step is None:
            return self._product_parts(product, answer)
        sentences = []
        for st in self._targets(parsed, product, answer):
            head = _cap(_step_head(st, product))
            parts = [_with_role(u) for u in st.usages if not (u.previous and not u.role)]
            if not parts and not st.tools:
                sentences.append(f"{head} names no parts or tools.")
                continue
            text = f"{head} uses the parts: {_join(parts)}." if parts else f"{head} names no parts."
            text += f" Tools: {_join(st.tools)}." if st.tools else " No other tool is named."
            sentences.append(text)
        answer.text = " ".join(sentences)
        answer.answerable = True

    def _product_parts(self, product: _Product, answer: Answer) -> None:
        rows = self._select(answer, PROCESS_QUERY, prod=_node(product.iri))
        numbers: dict[str, list[int]] = {}
        for row in rows:
            if row.get("pn"):
                numbers.setdefault(row["pn"].value, []).append(int(row["index"].value))
        if not numbers:
            raise _Unanswerable(f"The document of {product.label} gives no part numbers.")
        listed = [
            f"{pn} (step{'s' if len(set(idx)) > 1 else ''} {', '.join(str(i) for i in sorted(set(idx)))})"
            for pn, idx in sorted(numbers.items(), key=lambda kv: _natural(kv[0]))
        ]
        answer.text = f"{_cap(product.label)} uses {len(numbers)} numbered parts: {_join(listed)}."
        answer.answerable = True

    def _do_tools(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        if parsed.step is None:
            raise _Unanswerable(f"The question does not say which step of {product.label} it means.")
        sentences = []
        any_tool = False
        for st in self._targets(parsed, product, answer):
            tooling = [u.label() for u in st.usages if u.role == "tooling"]
            named = st.tools + tooling
            head = _step_head(st, product)
            if named:
                any_tool = True
                sentences.append(f"{_cap(head)} uses {_join(named)}.")
            else:
                sentences.append(f"The document names no tool for {head}.")
        answer.text = " ".join(sentences)
        answer.answerable = any_tool

    def _do_role(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        role = parsed.role or "base"
        answer.entities["role"] = role
        if parsed.step is None:
            raise _Unanswerable(f"The question does not say which step of {product.label} it means.")
        sentences = []
        stated = False
        for st in self._targets(parsed, product, answer):
            holders = [u for u in st.usages if u.role == role]
            head = _step_head(st, product)
            name = ROLE_NAMES[role]
            if holders:
                stated = True
                labels = []
                for u in holders:
                    if u.previous:
                        labels.append(f"the previous step assembly (the work piece from the steps before step {st.index})")
                    elif u.number:
                        labels.append(f"the {u.label()}")
                    elif role == "product" or u.name.lower() in (product.kind.lower(), "product"):
                        labels.append(f"the {u.name} ({product.label} itself)")
                    else:
                        labels.append(f"the {u.name} (named without a part number in this step)")
                plural = len(holders) > 1 or (
                    holders[0].name.endswith("s") and not holders[0].name.endswith("ss") and not holders[0].previous
                )
                verb = "are" if plural else "is"
                noun = name + ("s" if plural and name.endswith("part") else "")
                sentences.append(f"The {noun} of {head} {verb} {_join(labels)}.")
            elif role == "tooling" and st.tools:
                stated = True
                sentences.append(f"The document names no tooling part for {head}; the step uses {_join(st.tools)}.")
            else:
                roles = sorted({ROLE_NAMES[u.role] for u in st.usages if u.role})
                also = f" It states only the {_join(roles)}." if roles else " It states no part roles for this step."
                sentences.append(f"The document does not state the {name} of {head}.{also}")
        answer.text = " ".join(sentences)
        answer.answerable = stated

    def _do_part_role(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        name = parsed.feature or ""
        answer.entities["part"] = name
        sentences = []
        stated = False
        for st in self._targets(parsed, product, answer):
            head = _step_head(st, product)
            wanted = _canon(name)
            found = [
                u for u in st.usages
                if (u.number and u.number.lower() == wanted)
                or (wanted and (_canon(u.name) == wanted or _canon(u.name).endswith(" " + wanted) or wanted.endswith(" " + _canon(u.name))))
                or (u.previous and "previous" in wanted)
            ]
            if not found:
                sentences.append(f"{_cap(head)} does not mention the {name}.")
                continue
            for u in found:
                if u.role:
                    stated = True
                    sentences.append(f"In {head}, the {u.label().removeprefix('the ')} is the {ROLE_NAMES[u.role]}.")
                else:
                    sentences.append(f"The document does not state the role of the {u.name} in {head}.")
        answer.text = " ".join(sentences)
        answer.answerable = stated

    def _do_which_step(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        feature = parsed.feature or ""
        if not feature:
            raise _Unanswerable(f"The question does not say which operation, part or tool of {product.label} to look for.")
        answer.entities["feature"] = feature
        hits = self._feature_matches(answer, feature, product)
        if not hits:
            if not self._feature_known(answer, feature):
                raise _Unanswerable(f"The knowledge base does not mention \"{feature}\" in any process.")
            raise _Unanswerable(f"No step of {product.label} mentions {feature}.")
        steps = sorted({(h["index"], h["op"]) for h in hits})
        listed = _join([f"step {i} ({op})" for i, op in steps])
        answer.entities["steps"] = [i for i, _ in steps]
        answer.text = f"{_cap(product.label)} mentions {feature} in {listed}."
        answer.answerable = True

    def _do_quantity(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        name = parsed.feature or ""
        answer.entities["part"] = name
        sentences = []
        known = False
        wanted = " ".join(_stem(w) for w in _canon(name).split())
        for st in self._targets(parsed, product, answer):
            head = _step_head(st, product)
            found = [u for u in st.usages if wanted and " ".join(_stem(w) for w in _canon(u.name).split()).endswith(wanted)]
            if not found:
                sentences.append(f"{_cap(head)} does not mention {name}.")
                continue
            for u in found:
                if u.quantity is not None:
                    known = True
                    sentences.append(f"{_cap(head)} uses {_num(u.quantity)} {u.name}" + (f" {u.number}." if u.number else "."))
                else:
                    sentences.append(f"The document does not give the quantity of the {u.name} in {head}.")
        answer.text = " ".join(sentences)
        answer.answerable = known

    def _do_process(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        rows = self._select(answer, PROCESS_QUERY, prod=_node(product.iri))
        steps: dict[int, dict[str, Any]] = {}
        for row in rows:
            i = int(row["index"].value)
            st = steps.setdefault(i, {"op": row["op"].value, "parts": [], "iri": row["s"].value, "line": None})
            if row.get("pn") and row["pn"].value not in st["parts"]:
                st["parts"].append(row["pn"].value)
            if row.get("line"):
                st["line"] = int(row["line"].value)
        doc = v.document_name_from_graph(product.graph)
        items = []
        for i in sorted(steps):
            st = steps[i]
            parts = f" ({', '.join(st['parts'])})" if st["parts"] else ""
            items.append(f"{i}. {st['op']}{parts}")
            answer.evidence.append(Evidence(st["iri"], "ap:operationName", st["op"], doc, st["line"]))
        n = len(items)
        answer.text = f"{_cap(product.label)} is assembled in {n} step{'s' if n != 1 else ''}: " + "; ".join(items) + "."
        answer.answerable = True

    def _do_count(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        rows = self._select(answer, COUNT_QUERY, prod=_node(product.iri))
        n = int(rows[0]["n"].value) if rows else 0
        answer.evidence.append(Evidence(product.iri, "ap:hasStep", f"{n} steps", v.document_name_from_graph(product.graph)))
        answer.text = f"{_cap(product.label)} has {n} step{'s' if n != 1 else ''}."
        answer.answerable = True

    def _do_duration(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        sentences = []
        known = False
        for st in self._targets(parsed, product, answer):
            if st.duration is None:
                sentences.append(f"The document does not state the duration of {_step_head(st, product)}.")
            else:
                known = True
                sentences.append(f"{_cap(_step_head(st, product))} takes {_num(st.duration)} s.")
        answer.text = " ".join(sentences)
        answer.answerable = known

    def _do_total_time(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        rows = self._select(answer, TIMES_QUERY, prod=_node(product.iri))
        n = len(self._outline(product, answer))
        if not rows:
            raise _Unanswerable(f"The document does not state step times for {product.label}.")
        doc = v.document_name_from_graph(product.graph)
        total = 0.0
        for row in rows:
            total += float(row["dur"].value)
            answer.evidence.append(Evidence(row["s"].value, "ap:duration", row["dur"].value, doc))
        if len(rows) < n:
            answer.text = (
                f"The document states times for only {len(rows)} of the {n} steps of {product.label}; "
                f"those add up to {_num(total)} s."
            )
            answer.answerable = False
            return
        answer.text = f"The total assembly time of {product.label} is {_num(total)} s over its {n} steps."
        answer.answerable = True

    def _do_requires(self, parsed: Parsed, answer: Answer) -> None:
        product = self._product(parsed, answer)
        feature = parsed.feature or ""
        answer.entities["feature"] = feature
        scope = None
        if parsed.step is not None:
            scope = self._resolve_step(parsed, product, answer)
        hits = self._feature_matches(answer, feature, product)
        if scope is not None:
            hits = [h for h in hits if h["s"] == scope.iri]
        where = f"step {scope.index} of {product.label}" if scope else product.label
        if hits and scope is not None:
            answer.text = f"Yes, {where} ({scope.operation}) requires {feature}."
            answer.answerable = True
            return
        if hits:
            steps = sorted({(h["index"], h["op"]) for h in hits})
            listed = _join([f"step {i} ({op})" for i, op in steps])
            answer.text = f"Yes, {where} requires {feature}: {listed}."
            answer.answerable = True
            return
        if not self._feature_known(answer, feature):
            raise _Unanswerable(
                f"The knowledge base does not mention \"{feature}\" in any process, so it cannot say whether {where} requires it."
            )
        answer.text = f"No, {where} does not require {feature}: " + (
            "the step does not mention it." if scope is not None else "none of its steps mentions it."
        )
        answer.answerable = True

    def _do_products_requiring(self, parsed: Parsed, answer: Answer) -> None:
        feature = parsed.feature or ""
        if not feature:
            raise _Unanswerable("The question does not say which operation or tool the products should require.")
        answer.entities["feature"] = feature
        hits = self._feature_matches(answer, feature, None)
        by_product: dict[str, list[int]] = {}
        kinds: dict[str, str] = {}
        for h in hits:
            kind = h["kind"].lower()
            if parsed.kind_filter and not (kind == parsed.kind_filter or kind.endswith(" " + parsed.kind_filter)):
                continue
            by_product.setdefault(h["pid"], [])
            if h["index"] not in by_product[h["pid"]]:
                by_product[h["pid"]].append(h["index"])
            kinds[h["pid"]] = h["kind"]
        family = (parsed.kind_filter + "s") if parsed.kind_filter else "products"
        if not by_product:
            if not self._feature_known(answer, feature):
                raise _Unanswerable(f"The knowledge base does not mention \"{feature}\" in any process.")
            answer.text = f"No {family} in the knowledge base require {feature}."
            answer.answerable = True
            return
        items = []
        for pid in sorted(by_product, key=_natural):
            idx = sorted(by_product[pid])
            label = f"{kinds[pid]} {pid}" if kinds[pid] and kinds[pid] != "product" else pid
            items.append(f"{label} (step{'s' if len(idx) > 1 else ''} {', '.join(str(i) for i in idx)})")
        n = len(items)
        answer.text = f"{n} {family if n != 1 else family.rstrip('s')} require{'s' if n == 1 else ''} {feature}: {_join(items)}."
        answer.entities["products"] = sorted(by_product, key=_natural)
        answer.answerable = True

    def _feature_hits(self, answer: Answer, feature: str, product: Optional[_Product]) -> list[dict[str, Any]]:
        stems = _feature_words(feature)
        op_type = _feature_type(feature)
        bindings: dict[str, Any] = {f"w{i}": w for i, w in enumerate(stems, start=1)}
        if op_type:
            bindings["wtype"] = op_type
        if product is not None:
            bindings["prod"] = _node(product.iri)
        rows = self._select(answer, feature_query(len(stems), bool(op_type)), **bindings)
        phrase = _phrase_pattern(stems)
        catalog = self.catalog()
        hits = []
        seen = set()
        for row in rows:
            pid = row["pid"].value
            known = catalog.get(pid)
            if known is None or row["g"].value != known.graph:
                continue
            how = row["how"].value
            if how == "description":  # long text: the words as a phrase
                if not (phrase and phrase.search(row["text"].value)):
                    continue
            elif how != "operation type":  # a name: every word, in any order ("continuity ... test")
                if not all(re.search(_word_pattern(w), row["text"].value, re.IGNORECASE) for w in stems):
                    continue
            key = (pid, row["s"].value, how == "operation type")  # a type hit must not hide a word hit
            if key in seen:
                continue
            seen.add(key)
            hits.append(
                {"pid": pid, "kind": known.kind, "s": row["s"].value, "index": int(row["index"].value),
                 "op": row["op"].value, "how": how}
            )
            answer.evidence.append(
                Evidence(row["s"].value, "ap:operationName", row["op"].value, v.document_name_from_graph(row["g"].value))
            )
        return hits

    def _feature_matches(self, answer: Answer, feature: str, product: Optional[_Product]) -> list[dict[str, Any]]:
        """Steps that mention the feature; its operation type stands in only where its words appear nowhere.

        "continuity test" must not match every inspection step, but "engraving" may find the
        laser-marking steps when no document uses the word.
        """
        hits = self._feature_hits(answer, feature, product)
        lexical = [h for h in hits if h["how"] != "operation type"]
        if lexical:
            return lexical
        typed = [h for h in hits if h["how"] == "operation type"]
        if not typed or product is None:
            return typed
        anywhere = [h for h in self._feature_hits(answer, feature, None) if h["how"] != "operation type"]
        return [] if anywhere else typed

    def _feature_known(self, answer: Answer, feature: str) -> bool:
        if _feature_type(feature):
            return True
        return bool(self._feature_hits(answer, feature, None))

    # -- retrieval for explain and for questions the engine cannot interpret

    def _attach_retrieval(self, answer: Answer) -> None:
        seeds = [e["iri"] for key in ("step", "product") if isinstance(e := answer.entities.get(key), dict) and e.get("iri")]
        seeds = [t["iri"] for t in answer.entities.get("target_steps", [])] + seeds
        try:
            retriever = self.retriever()
            result = retriever.retrieve(answer.question, seeds=seeds)
        except Exception as exc:  # retrieval is an aid here; the answer stands without it
            from assemplanner.errors import AssemPlannerError

            if not isinstance(exc, AssemPlannerError):
                raise
            answer.notes.append(f"retrieval failed: {exc}")
            return
        answer.retrieval = result.to_dict()
        if answer.intent == "unknown":
            answer.evidence.extend(Evidence(t.subject, t.predicate, t.object, t.document, t.line) for t in result.triples[:12])
            answer.queries.extend(QueryRun(q, b, n) for q, b, n in result.queries)


# ---------------------------------------------------------------------------- helpers


def _node(value: str) -> Term:
    """A store IRI as a binding; rdf.iri refuses anything that is not a plain IRI (a hostile server's reply)."""
    from assemplanner.knowledge.rdf import iri

    iri(value)
    return Term("uri", value)


def answer_question(kb: KnowledgeBase, question: str, **kwargs: Any) -> Answer:
    return QAEngine(kb, **kwargs).ask(question)


def _describe(st: _StepData, product: _Product, lead: Optional[str] = None) -> str:
    """'Step 3 of connector cm1 is "Install insulator": ...' (or `lead` instead of 'Step 3 of connector cm1 is')."""
    text = (lead if lead is not None else f"Step {st.index} of {product.label} is") + f' "{st.operation}"'
    if st.code:
        text += f" ({st.code})"
    text += f": {st.description}" if st.description else "."
    if not text.endswith((".", "!", "?")):
        text += "."
    said = (st.description or "").lower()
    missing = [u for u in st.usages if u.number and u.number.lower() not in said]
    if missing or (st.usages and not st.description):
        labels = [_with_role(u) for u in st.usages if not u.previous or u.role]
        if labels:
            text += f" Parts: {_join(labels)}."
    tools = [t for t in st.tools if t.lower() not in said]
    if tools:
        text += f" Tools: {_join(tools)}."
    if st.duration is not None:
        text += f" Time: {_num(st.duration)} s."
    if st.document:
        text += f" (Source: {st.document}" + (f", line {st.line})" if st.line else ")")
    return text


ROLE_SHORT = {"base": "base part", "assembly": "assembly part", "tooling": "tooling", "product": "product"}


def _with_role(u: _Usage) -> str:
    label = u.label()
    if u.role:
        label += f" ({ROLE_SHORT[u.role]})"
    if not u.number and not u.previous:
        label += " (no part number given)"
    return label


def _evidence(st: _StepData) -> list[Evidence]:
    return [Evidence(s, _compact(p), o, st.document, st.line) for s, p, o in st.triples]


def _compact(iri: str) -> str:
    for prefix, ns in v.PREFIXES.items():
        if iri.startswith(ns):
            return f"{prefix}:{iri[len(ns):]}"
    return iri


def _match_operation(phrase: str, outline: list[_OutlineStep]) -> list[_OutlineStep]:
    """Steps whose operation the phrase names: exact name, name inside the phrase, all words, then type."""
    from assemplanner.knowledge.optypes import classify

    p = _canon(phrase)
    if not p:
        return []
    exact = [s for s in outline if _canon(s.operation) == p]
    if exact:
        return exact
    inside = [s for s in outline if _canon(s.operation) and re.search(rf"(?:^| ){re.escape(_canon(s.operation))}(?: |$)", p)]
    if inside:
        longest = max(len(_canon(s.operation)) for s in inside)
        return [s for s in inside if len(_canon(s.operation)) == longest]
    words = [w for w in p.split() if w not in _STOP]
    if words:
        allw = [s for s in outline if all(any(_word_match(w, o) for o in _canon(s.operation).split()) for w in words)]
        if allw:
            return allw
    op_type = classify(phrase)
    if op_type not in ("other", "insertion"):
        return [s for s in outline if s.op_type == op_type]
    return []


def _word_match(asked: str, word: str) -> bool:
    """'installation' names 'install', 'marking' names 'mark': shared stems of four letters or more."""
    a, w = _stem(asked), _stem(word)
    if a == w:
        return True
    return min(len(a), len(w)) >= 4 and (a.startswith(w) or w.startswith(a))


_STOP = {"the", "a", "an", "of", "for", "in", "on", "step", "operation", "process", "is", "done", "performed", "that", "which"}


def _canon(text: str) -> str:
    return " ".join(re.sub(r"[^a-z0-9]+", " ", text.lower().replace("-", " ")).split())


def _stem(word: str) -> str:
    """A crude English stem, enough to match 'marking'/'mark', 'cores'/'core', 'fitted'/'fit'."""
    w = word
    if len(w) > 7 and w.endswith("ation"):  # "installation" -> "install"
        return w[:-5]
    if len(w) > 6 and w.endswith("ion") and w[-4] in "ct":  # "inspection" -> "inspect"
        return w[:-3]
    if len(w) > 5 and w.endswith("ing"):
        w = w[:-3]
    elif len(w) > 4 and w.endswith("ed"):
        w = w[:-2]
    elif len(w) > 4 and w.endswith("ies"):
        return w[:-3] + "y"
    elif w.endswith(("ches", "shes", "sses", "xes", "zes")):
        return w[:-2]
    elif len(w) > 3 and w.endswith("s") and not w.endswith("ss"):
        return w[:-1]
    else:
        return w
    if len(w) > 2 and w[-1] == w[-2] and w[-1] in "bdgmnpt":  # "fitted" -> "fitt" -> "fit"
        w = w[:-1]
    return w


def _feature_words(feature: str) -> list[str]:
    """The stems of a feature's words ('laser marking' -> ['laser', 'mark'])."""
    words = [w for w in re.split(r"[^a-z0-9]+", feature.lower()) if w and w not in _STOP and w not in ("and", "or", "with", "to")]
    return [_stem(w) for w in words[:6]]


_SUFFIX = r"(?:s|es|ed|d|ing|ings|e|er|ers|ion|ions|ation|ations)?"


def _word_pattern(stem: str) -> str:
    """A stem as a whole word with its usual endings: 'press' matches 'pressing', not 'pressure'."""
    return r"\b" + re.escape(stem) + re.escape(stem[-1]) + "?" + _SUFFIX + r"\b"


def _phrase_pattern(stems: list[str]) -> Optional["re.Pattern[str]"]:
    """The stems as a phrase: whole words, in order, at most two other words between two of them."""
    if not stems:
        return None
    gap = r"(?:[\s-]+\w+){0,2}[\s-]+"
    return re.compile(gap.join(_word_pattern(w) for w in stems), re.IGNORECASE)


def _feature_type(feature: str) -> Optional[str]:
    """The operation type a feature names, unless it names a tool ('electric screwdriver' is not screwing)."""
    from assemplanner.knowledge.optypes import classify

    words = feature.lower().split()
    if not words or words[-1] in TOOLISH:
        return None
    t = classify(feature)
    return None if t in ("other", "insertion") else t


def _code_number(code: str) -> Optional[int]:
    m = re.search(r"\d+", code)
    return int(m.group(0)) if m else None


def _join(items: list[str]) -> str:
    items = [i for i in items if i]
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def _step_head(st: _StepData, product: _Product) -> str:
    """How every answer names a step: "step 8 of connector cm1 (insert pin)"."""
    return f"step {st.index} of {product.label} ({st.operation})"


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]


def _lower_first(text: str) -> str:
    return "step" + text[4:] if text.startswith("Step") else text


def _natural(text: str) -> tuple:
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text.lower()))
