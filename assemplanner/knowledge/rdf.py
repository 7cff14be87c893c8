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
    if isinstance(value, bool):
        return f'"{str(value).lower()}"^^<{v.XSD}boolean>'
    if isinstance(value, int):
        return f'"{value}"^^<{v.XSD}integer>'
    if isinstance(value, float):
        text = f"{value:.6f}".rstrip("0")
        text = text + "0" if text.endswith(".") else text
        return f'"{text}"^^<{v.XSD}decimal>'
    text = str(value)
    if _NEEDS_ESCAPE.search(text):
        text = _NEEDS_ESCAPE.sub(_escape, text)
    return f'"{text}"'


def _t(s: str, p: str, o: str) -> str:
    return f"{s} {p} {o} ."


def document_triples(doc: Document) -> list[str]:
    """N-Triples statements for one document (its named graph's content), deterministic."""
    out: list[str] = []
    A = lambda name: f"<{v.NS}{name}>"  # noqa: E731 - vocabulary term
    a = f"<{v.RDF}type>"
    label = f"<{v.RDFS}label>"
    derived = f"<{v.PROV}wasDerivedFrom>"
    d = iri(v.document_iri(doc.name))
    out += [
        _t(d, a, A("Document")),
        _t(d, a, f"<{v.PROV}Entity>"),
        _t(d, A("documentName"), literal(doc.name)),
        _t(d, f"<{v.DCTERMS}source>", literal(doc.source)),
        _t(d, A("sha256"), literal(doc.sha256)),
        _t(d, A("reader"), literal(doc.reader)),
    ]
    for product in doc.products:
        p = iri(v.product_iri(product.id))
        out += [
            _t(p, a, A("Product")),
            _t(p, A("productId"), literal(product.id)),
            _t(p, A("productKind"), literal(product.kind)),
            _t(p, A("stepCount"), literal(len(product.steps))),
            _t(p, A("precedenceSource"), literal("explicit" if product.explicit_precedence else "document order")),
            _t(p, derived, d),
        ]
        if product.title:
            out.append(_t(p, f"<{v.DCTERMS}title>", literal(product.title)))
        if product.line:
            out.append(_t(p, A("sourceLine"), literal(product.line)))
        if product.location:
            out.append(_t(p, A("sourceLocation"), literal(product.location)))
        for note in product.notes:
            out.append(_t(p, A("readingNote"), literal(note)))
        by_index = {s.index: s for s in product.steps}
        for before, after in product.precedence():
            out.append(_t(iri(v.step_iri(product.id, after)), A("predecessor"), iri(v.step_iri(product.id, before))))
        for cur, nxt in zip(product.steps, product.steps[1:]):
            out.append(_t(iri(v.step_iri(product.id, cur.index)), A("nextStep"), iri(v.step_iri(product.id, nxt.index))))
        for step in by_index.values():
            s = iri(v.step_iri(product.id, step.index))
            out += [
                _t(p, A("hasStep"), s),
                _t(s, a, A("Step")),
                _t(s, A("stepOf"), p),
                _t(s, A("stepIndex"), literal(step.index)),
                _t(s, A("operationName"), literal(step.operation)),
                _t(s, A("operationType"), literal(step.op_type)),
                _t(s, derived, d),
            ]
            if step.description:
                out.append(_t(s, f"<{v.DCTERMS}description>", literal(step.description)))
            if step.op_code:
                out.append(_t(s, A("operationCode"), literal(step.op_code)))
            if step.duration is not None:
                out.append(_t(s, A("duration"), literal(float(step.duration))))
            if step.line:
                out.append(_t(s, A("sourceLine"), literal(step.line)))
            if step.location:
                out.append(_t(s, A("sourceLocation"), literal(step.location)))
            if step.text:
                out.append(_t(s, A("sourceText"), literal(step.text)))
            for tool in step.tools:
                t = iri(v.tool_iri(tool))
                out += [_t(s, A("usesTool"), t), _t(t, a, A("Tool")), _t(t, label, literal(tool))]
            for k, usage in enumerate(step.parts, start=1):
                u = iri(v.usage_iri(product.id, step.index, k))
                out += [
                    _t(s, A("hasPartUsage"), u),
                    _t(u, a, A("PartUsage")),
                    _t(u, A("usageIndex"), literal(k)),
                    _t(u, A("partName"), literal(usage.name)),
                ]
                if usage.part_number:
                    part = iri(v.part_iri(usage.part_number))
                    out += [
                        _t(u, A("part"), part),
                        _t(part, a, A("Part")),
                        _t(part, A("partNumber"), literal(usage.part_number)),
                        _t(part, label, literal(usage.name)),
                    ]
                if usage.quantity is not None:
                    q = usage.quantity
                    out.append(_t(u, A("quantity"), literal(int(q) if float(q).is_integer() else float(q))))
                if usage.role:
                    out.append(_t(u, A("role"), iri(v.ROLE_IRIS[usage.role])))
                if usage.previous_assembly:
                    out.append(_t(u, A("previousAssembly"), literal(True)))
    return list(dict.fromkeys(out))  # a tool or part named twice in a document is one statement


PRODUCT_QUERY = v.SPARQL_PREFIXES + """
SELECT ?pid ?kind ?title ?line ?src ?doc ?step ?index ?op ?desc ?code ?type ?dur ?sline ?text ?g WHERE {
  GRAPH ?g {
    ?p a ap:Product ; ap:productId ?pid .
    OPTIONAL { ?p ap:productKind ?kind }
    OPTIONAL { ?p dcterms:title ?title }
    OPTIONAL { ?p ap:sourceLine ?line }
    OPTIONAL { ?p ap:precedenceSource ?src }
    ?p ap:hasStep ?step . ?step ap:stepIndex ?index ; ap:operationName ?op .
    OPTIONAL { ?step dcterms:description ?desc }
    OPTIONAL { ?step ap:operationCode ?code }
    OPTIONAL { ?step ap:operationType ?type }
    OPTIONAL { ?step ap:duration ?dur }
    OPTIONAL { ?step ap:sourceLine ?sline }
    OPTIONAL { ?step ap:sourceText ?text }
  }
  FILTER(LCASE(STR(?pid)) = LCASE(STR(?wanted)))
} ORDER BY ?g ?index
"""
