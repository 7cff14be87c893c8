"""The mapping between the document model and RDF (vocabulary: vocab.ttl).

`document_triples` turns a checked Document into N-Triples statements, all destined for the
document's own named graph; `PRODUCT_QUERY` is how `KnowledgeBase.load_product` reads a process back,
for balancing and planning. Terms are written as N-Triples text so the same
statements go to the embedded store and to a remote SPARQL endpoint.
"""

from __future__ import annotations

import re

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.model import Document

_ESCAPES = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r", "\t": "\\t"}
_NEEDS_ESCAPE = re.compile(r'[\\"\x00-\x1f\x7f]')


def _escape(m: "re.Match[str]") -> str:
    c = m.group(0)
    return _ESCAPES.get(c) or f"\\u{ord(c):04X}"


def iri(value: str) -> str:
    if any(c in value for c in '<>"{}|^`\\ \n'):
        raise ValueError(f"not a valid IRI: {value!r}")
    return f"<{value}>"


def literal(value: object) -> str:
    """An N-Triples literal: str -> xsd:string, bool, int -> xsd:integer, float -> xsd:decimal."""
    kind = type(value)
    if kind is str:
        if _NEEDS_ESCAPE.search(value) is None:  # the common case, kept fast for large documents
            return f'"{value}"'
        return '"' + _NEEDS_ESCAPE.sub(_escape, value) + '"'
    if kind is int:
        return f'"{value}"^^<{_XSD_INTEGER}>'
    if isinstance(value, bool):
        return f'"{str(value).lower()}"^^<{v.XSD}boolean>'
    if isinstance(value, int):
        return f'"{int(value)}"^^<{_XSD_INTEGER}>'
    if isinstance(value, float):
        text = f"{value:.6f}".rstrip("0")
        text = text + "0" if text.endswith(".") else text
        return f'"{text}"^^<{v.XSD}decimal>'
    text = str(value)
    if _NEEDS_ESCAPE.search(text):
        text = _NEEDS_ESCAPE.sub(_escape, text)
    return f'"{text}"'


_XSD_INTEGER = v.XSD + "integer"


def _t(s: str, p: str, o: str) -> str:
    return f"{s} {p} {o} ."


def document_triples(doc: Document) -> list[str]:
    """N-Triples statements for one document (its named graph's content), deterministic.

    Written for speed on large documents (a million statements in a few seconds): IRIs are
    minted once per product, step, tool and part, and minted IRIs, being percent-encoded, skip
    the validity check of `iri`.
    """
    out: list[str] = []
    add = out.append
    NS = v.NS
    a = f"<{v.RDF}type>"
    label = f"<{v.RDFS}label>"
    derived = f"<{v.PROV}wasDerivedFrom>"
    description = f"<{v.DCTERMS}description>"
    (T_DOC, T_PRODUCT, T_STEP, T_TOOL, T_PARTUSAGE, T_PART, P_NAME, P_PID, P_KIND, P_COUNT, P_PREC, P_LINE, P_PRED,
     P_NEXT, P_HAS, P_OF, P_INDEX, P_OPNAME, P_OPTYPE, P_OPCODE, P_DUR, P_TEXT, P_TOOL, P_HASUSE, P_UIDX, P_PNAME,
     P_PART, P_PNUM, P_QTY, P_ROLE, P_PREV) = (f"<{NS}{n}>" for n in (
        "Document", "Product", "Step", "Tool", "PartUsage", "Part", "documentName", "productId", "productKind",
        "stepCount", "precedenceSource", "sourceLine", "predecessor", "nextStep", "hasStep", "stepOf", "stepIndex",
        "operationName", "operationType", "operationCode", "duration", "sourceText", "usesTool", "hasPartUsage",
        "usageIndex", "partName", "part", "partNumber", "quantity", "role", "previousAssembly"))
    roles = {k: f"<{val}>" for k, val in v.ROLE_IRIS.items()}
    tools: dict[str, str] = {}
    parts: dict[str, str] = {}
    # Statements about shared nodes (tools, parts) recur across steps: each is written once,
    # which keeps the output free of duplicates without a pass over a million statements.
    shared: set[str] = set()
    once: set[str] = set()

    def add_once(statement: str) -> None:
        if statement not in once:
            once.add(statement)
            add(statement)

    seen_products: set[str] = set()
    repeated = False  # a product twice in one document: then its statements can repeat
    d = iri(v.document_iri(doc.name))
    out += [
        _t(d, a, T_DOC),
        _t(d, a, f"<{v.PROV}Entity>"),
        _t(d, P_NAME, literal(doc.name)),
        _t(d, f"<{v.DCTERMS}source>", literal(doc.source)),
        _t(d, A_SHA256, literal(doc.sha256)),
        _t(d, A_READER, literal(doc.reader)),
    ]
    true = literal(True)
    for product in doc.products:
        base = v.product_iri(product.id)
        repeated = repeated or base in seen_products
        seen_products.add(base)
        p = f"<{base}>"
        out += [
            _t(p, a, T_PRODUCT),
            _t(p, P_PID, literal(product.id)),
            _t(p, P_KIND, literal(product.kind)),
            _t(p, P_COUNT, literal(len(product.steps))),
            _t(p, P_PREC, literal("explicit" if product.explicit_precedence else "document order")),
            _t(p, derived, d),
        ]
        if product.title:
            add(_t(p, f"<{v.DCTERMS}title>", literal(product.title)))
        if product.line:
            add(_t(p, P_LINE, literal(product.line)))
        if product.location:
            add(_t(p, P_LOCATION, literal(product.location)))
        for note in product.notes:
            add(_t(p, P_NOTE, literal(note)))
        step_base = base + "/step/"
        by_index = {s.index: s for s in product.steps}
        for before, after in product.precedence():
            add(f"<{step_base}{after}> {P_PRED} <{step_base}{before}> .")
        for cur, nxt in zip(product.steps, product.steps[1:]):
            add(f"<{step_base}{cur.index}> {P_NEXT} <{step_base}{nxt.index}> .")
        for step in by_index.values():
            s = f"<{step_base}{step.index}>"
            out += [
                _t(p, P_HAS, s),
                _t(s, a, T_STEP),
                _t(s, P_OF, p),
                _t(s, P_INDEX, literal(step.index)),
                _t(s, P_OPNAME, literal(step.operation)),
                _t(s, P_OPTYPE, literal(step.op_type)),
                _t(s, derived, d),
            ]
            if step.description:
                add(_t(s, description, literal(step.description)))
            if step.op_code:
                add(_t(s, P_OPCODE, literal(step.op_code)))
            if step.duration is not None:
                add(_t(s, P_DUR, literal(float(step.duration))))
            if step.line:
                add(_t(s, P_LINE, literal(step.line)))
            if step.location:
                add(_t(s, P_LOCATION, literal(step.location)))
            if step.text:
                add(_t(s, P_TEXT, literal(step.text)))
            used: set[str] = set()
            for tool in step.tools:
                t = tools.get(tool)
                if t is None:
                    t = tools[tool] = f"<{v.tool_iri(tool)}>"
                if t not in used:  # two spellings of one tool mint one IRI
                    used.add(t)
                    add(_t(s, P_TOOL, t))
                if t not in shared:
                    shared.add(t)
                    add(_t(t, a, T_TOOL))
                add_once(_t(t, label, literal(tool)))
            for k, usage in enumerate(step.parts, start=1):
                u = f"<{step_base}{step.index}/usage/{k}>"
                out += [
                    _t(s, P_HASUSE, u),
                    _t(u, a, T_PARTUSAGE),
                    _t(u, P_UIDX, literal(k)),
                    _t(u, P_PNAME, literal(usage.name)),
                ]
                if usage.part_number:
                    part = parts.get(usage.part_number)
                    if part is None:
                        part = f"<{v.part_iri(usage.part_number)}>"
                        parts[usage.part_number] = part
                        add(_t(u, P_PART, part))
                        if part not in shared:
                            shared.add(part)
                            add(_t(part, a, T_PART))
                        add_once(_t(part, P_PNUM, literal(usage.part_number)))
                    else:
                        add(_t(u, P_PART, part))
                    add_once(_t(part, label, literal(usage.name)))
                if usage.quantity is not None:
                    q = usage.quantity
                    add(_t(u, P_QTY, literal(int(q) if float(q).is_integer() else float(q))))
                if usage.role:
                    add(_t(u, P_ROLE, roles[usage.role]))
                if usage.previous_assembly:
                    add(_t(u, P_PREV, true))
    return list(dict.fromkeys(out)) if repeated else out


P_LOCATION = f"<{v.NS}sourceLocation>"
P_NOTE = f"<{v.NS}readingNote>"
A_SHA256 = f"<{v.NS}sha256>"
A_READER = f"<{v.NS}reader>"


PRODUCT_QUERY = v.SPARQL_PREFIXES + """
SELECT ?pid ?kind ?title ?line ?loc ?src ?doc ?step ?index ?op ?desc ?code ?type ?dur ?sline ?sloc ?text ?g WHERE {
  GRAPH ?g {
    ?p a ap:Product ; ap:productId ?pid .
    OPTIONAL { ?p ap:productKind ?kind }
    OPTIONAL { ?p dcterms:title ?title }
    OPTIONAL { ?p ap:sourceLine ?line }
    OPTIONAL { ?p ap:sourceLocation ?loc }
    OPTIONAL { ?p ap:precedenceSource ?src }
    ?p ap:hasStep ?step . ?step ap:stepIndex ?index ; ap:operationName ?op .
    OPTIONAL { ?step dcterms:description ?desc }
    OPTIONAL { ?step ap:operationCode ?code }
    OPTIONAL { ?step ap:operationType ?type }
    OPTIONAL { ?step ap:duration ?dur }
    OPTIONAL { ?step ap:sourceLine ?sline }
    OPTIONAL { ?step ap:sourceLocation ?sloc }
    OPTIONAL { ?step ap:sourceText ?text }
  }
  FILTER(LCASE(STR(?pid)) = LCASE(STR(?wanted)))
} ORDER BY ?g ?index
"""
