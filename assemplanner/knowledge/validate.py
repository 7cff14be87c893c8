"""`kb validate`: conflicts and gaps across the whole knowledge base.

The incremental merge keeps what documents say, including where they disagree; this module
reports it instead of silently merging it away. Every check is a SPARQL query over the
named graphs, so it runs the same on the embedded store and on a remote server.

Levels: `error` (the process cannot be trusted: a step with no operation, a predecessor
cycle, a product defined twice, also as 'BV40' and 'bv40'), `conflict` (documents disagree: one
part number with two names), `warning` (a gap planning will hit: a step with no time; a product
name a reader could read two ways, issue 12 §1: its ap:readingNote, or an ID that holds a kind
such as 'ball valve bv40' beside a product bv40).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.model import find_cycle
from assemplanner.knowledge.store import KnowledgeBase

P = v.SPARQL_PREFIXES


@dataclass
class Finding:
    level: str  # error | conflict | warning
    code: str
    message: str
    where: str = ""

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def _doc(graph: str) -> str:
    return v.document_name_from_graph(graph) or graph


def validate(kb: KnowledgeBase) -> list[Finding]:
    findings: list[Finding] = []

    # One part number, several names (within or across documents).
    rows = kb.select(
        P
        + """SELECT ?num ?name ?g (MIN(?line) AS ?first) WHERE {
             GRAPH ?g { ?u ap:part ?part ; ap:partName ?name . ?part ap:partNumber ?num .
                        ?s ap:hasPartUsage ?u . OPTIONAL { ?s ap:sourceLine ?line } } }
           GROUP BY ?num ?name ?g ORDER BY ?num ?name"""
    )
    names: dict[str, dict[str, list[str]]] = {}
    for r in rows:
        where = f"{_doc(r['g'].value)}:{r['first'].value}" if r.get("first") else _doc(r["g"].value)
        names.setdefault(r["num"].value.lower(), {}).setdefault(r["name"].value.lower(), []).append(where)
    for num, by_name in sorted(names.items()):
        distinct = {_singular(n) for n in by_name}
        if len(distinct) > 1:
            listed = "; ".join(f"{n!r} ({', '.join(w)})" for n, w in sorted(by_name.items()))
            findings.append(Finding("conflict", "part-names", f"part number {num} has {len(by_name)} names: {listed}",
                                    next(iter(by_name.values()))[0]))

    # One product defined by several documents (IRIs are case-folded: 'BV40' and 'bv40' are one product).
    rows = kb.select(P + "SELECT ?p (SAMPLE(?pid) AS ?id) (GROUP_CONCAT(DISTINCT STR(?g); separator=' ') AS ?gs) "
                     "(COUNT(DISTINCT ?g) AS ?n) WHERE { GRAPH ?g { ?p a ap:Product ; ap:productId ?pid } } "
                     "GROUP BY ?p HAVING (COUNT(DISTINCT ?g) > 1)")
    for r in rows:
        docs = ", ".join(sorted(_doc(g) for g in r["gs"].value.split()))
        findings.append(Finding("error", "product-twice", f"product {r['id'].value} is defined by {r['n'].value} documents: {docs}"))

    findings += _product_readings(kb)

    # Steps with no operation name (possible in RDF documents loaded as they are).
    rows = kb.select(P + """SELECT ?g ?pid ?i WHERE { GRAPH ?g { ?p ap:productId ?pid ; ap:hasStep ?s .
                               OPTIONAL { ?s ap:stepIndex ?i } FILTER NOT EXISTS { ?s ap:operationName ?op } } }""")
    for r in rows:
        idx = r["i"].value if r.get("i") else "?"
        findings.append(Finding("error", "no-operation", f"step {idx} of {r['pid'].value} has no operation", _doc(r["g"].value)))

    # Predecessor cycles, per product.
    rows = kb.select(P + """SELECT ?g ?pid ?a ?b WHERE { GRAPH ?g { ?p ap:productId ?pid ; ap:hasStep ?sb .
                              ?sb ap:predecessor ?sa . ?sa ap:stepIndex ?a . ?sb ap:stepIndex ?b } }""")
    edges: dict[tuple[str, str], list[tuple[int, int]]] = {}
    for r in rows:
        edges.setdefault((r["g"].value, r["pid"].value), []).append((int(r["a"].value), int(r["b"].value)))
    for (g, pid), es in sorted(edges.items()):
        cycle = find_cycle(es)
        if cycle:
            findings.append(Finding("error", "cycle", f"precedence cycle in {pid}: steps {' -> '.join(map(str, cycle))}", _doc(g)))

    # Steps with no time: balancing needs one per step.
    rows = kb.select(P + """SELECT ?g ?pid (COUNT(?s) AS ?n) (SAMPLE(?all) AS ?total) WHERE { GRAPH ?g {
                              ?p ap:productId ?pid ; ap:stepCount ?all ; ap:hasStep ?s .
                              FILTER NOT EXISTS { ?s ap:duration ?d } } } GROUP BY ?g ?pid ORDER BY ?g ?pid""")
    missing = [(r["g"].value, r["pid"].value, int(r["n"].value), int(r["total"].value)) for r in rows]
    by_doc: dict[str, list[str]] = {}
    for g, pid, n, total in missing:
        by_doc.setdefault(g, []).append(pid if n == total else f"{pid} ({n} of {total} steps)")
    for g, pids in sorted(by_doc.items()):
        shown = ", ".join(pids[:8]) + (f" and {len(pids) - 8} more" if len(pids) > 8 else "")
        findings.append(Finding("warning", "no-time", f"steps without a time (cannot be balanced): {shown}", _doc(g)))
    return findings


def _product_readings(kb: KnowledgeBase) -> list[Finding]:
    """Product names with two possible readings: what the readers noted, and IDs that hold a kind."""
    from assemplanner.knowledge.readers.naming import product_key, split_name

    out = []
    rows = kb.select(P + """SELECT ?g ?pid ?note ?line ?loc WHERE { GRAPH ?g { ?p ap:productId ?pid ; ap:readingNote ?note .
                              OPTIONAL { ?p ap:sourceLine ?line } OPTIONAL { ?p ap:sourceLocation ?loc } } } ORDER BY ?g ?pid ?note""")
    for r in rows:
        at = _note_place(r["note"].value) or (r["loc"].value if r.get("loc") else r["line"].value if r.get("line") else "")
        where = f"{_doc(r['g'].value)}:{at}" if at else _doc(r["g"].value)
        out.append(Finding("warning", "product-reading", f"product {r['pid'].value}: {r['note'].value}", where))
    products = kb.select(P + "SELECT DISTINCT ?g ?pid WHERE { GRAPH ?g { ?p a ap:Product ; ap:productId ?pid } } ORDER BY ?g ?pid")
    ids = {product_key(r["pid"].value): (r["pid"].value, _doc(r["g"].value)) for r in products}
    for r in products:
        pid = r["pid"].value
        kind, short = split_name(pid)
        if kind is None or product_key(short) == product_key(pid):
            continue
        other = ids.get(product_key(short))
        also = f"; {other[1]} names product {other[0]}, which may be the same" if other else ""
        out.append(Finding(
            "warning", "product-reading",
            f"product ID {pid!r} reads as kind {kind!r} and ID {short!r}{also}; give the ID alone ({short}) and the kind apart",
            _doc(r["g"].value),
        ))
    return out


# The place a reader's note starts with, as the readers word it ('line 3 above the first step is read as a
# note, not a step', "cell Routing!A2 ...", 'paragraph 2 ...', 'page 1 line 2 ...', 'table 1 row 3 ...'): the
# finding is there, not at the product's title. A note about the name itself names no place and stays at the title.
_NOTE_PLACE = re.compile(
    r"(?:line (?P<line>\d+)|cell (?P<cell>.+?![A-Z]+\d+)"  # a sheet name may be quoted, with spaces
    r"|(?P<place>(?:page \d+ )?(?:paragraph \d+|line \d+|table \d+ row \d+(?: column \d+)?)|page \d+)) "
)


def _note_place(note: str) -> str:
    """Where a note is, as a finding's place is written: '3' (a line), 'Routing!A2', 'paragraph 2'; '' if it says none."""
    m = _NOTE_PLACE.match(note)
    if not m:
        return ""
    return m.group("line") or m.group("cell") or m.group("place")


def _singular(name: str) -> str:
    """'socket parts' and 'socket part' are one name; 'O-rings' and 'O-ring', 'micro switches' and 'micro switch',
    'hex bolts M6' and 'hex bolt M6' too (a plural needs not be the last word)."""
    return " ".join(_singular_word(w) for w in name.split())


def _singular_word(word: str) -> str:
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes", "zes")):
        return word[:-2]
    if len(word) > 2 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word
