"""The SPARQL the question families run, over the documented vocabulary (knowledge/vocab.ttl).

Templates only: every value that comes from a question is bound by `KnowledgeBase.select`
(an escaped VALUES block), never formatted into the text. Every query names its graphs
(`GRAPH ?g { ... }`), so it runs unchanged on a remote server without a union default graph.
"""

from __future__ import annotations

import re

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.store import Term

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
SUBGRAPH = """
    { ?s ?p ?o . BIND(?s AS ?x) }
    UNION { ?s ap:hasPartUsage ?x . ?x ?p ?o }
    UNION { ?s ap:hasPartUsage ?u . ?u ap:part ?x . ?x ap:partNumber ?o . BIND(ap:partNumber AS ?p) }
    UNION { ?s ap:usesTool ?x . ?x rdfs:label ?o . BIND(rdfs:label AS ?p) }"""
STEP_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {" + SUBGRAPH + "\n  }\n}"
NEXT_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?cur ap:nextStep ?s ." + SUBGRAPH + "\n  }\n}"
PRED_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?cur ap:predecessor ?s ." + SUBGRAPH + "\n  }\n}"
# The precedence graph (ap:predecessor: the document's own, or document order when it gives none):
# the direct successors, and everything before or after a step (a property path).
SUCC_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?s ap:predecessor ?cur ." + SUBGRAPH + "\n  }\n}"
BEFORE_ALL_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?cur ap:predecessor+ ?s ." + SUBGRAPH + "\n  }\n}"
AFTER_ALL_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?s ap:predecessor+ ?cur ." + SUBGRAPH + "\n  }\n}"
# Every (step, direct predecessor) pair of a product: the graph a yes/no order question is read from (qa/sequence.py).
ORDER_PAIRS_QUERY = P + """SELECT ?s ?pre WHERE { GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:predecessor ?pre } }"""
# Every step of a product with its subgraph: the vocabulary a step named in loose words is found in (qa/locate.py).
PRODUCT_STEPS_QUERY = P + "SELECT ?g ?s ?x ?p ?o WHERE {\n  GRAPH ?g {\n    ?prod ap:hasStep ?s ." + SUBGRAPH + "\n  }\n}"

PROCESS_QUERY = P + """SELECT ?s ?index ?op ?line ?pn WHERE {
  GRAPH ?g {
    ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op .
    # OPTIONAL, not a UNION of the two: a step with neither (an office document's test step) is still a step
    OPTIONAL { ?s ap:sourceLine ?line } OPTIONAL { ?s ap:hasPartUsage ?u . ?u ap:part ?part . ?part ap:partNumber ?pn }
  }
} ORDER BY ?index"""

# Every tool of a product, and every part usage with a role (tooling parts are fixtures, not parts to fit).
TOOLS_QUERY = P + """SELECT ?s ?index ?op ?tool ?g WHERE {
  GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op ; ap:usesTool ?t . ?t rdfs:label ?tool }
} ORDER BY ?index"""

ROLES_QUERY = P + """SELECT ?s ?index ?name ?pn ?role ?g WHERE {
  GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:hasPartUsage ?u . ?u ap:role ?role ; ap:partName ?name ;
             ap:part ?part . ?part ap:partNumber ?pn }
} ORDER BY ?index"""

# The products whose steps use a part number (?pn bound, lower case): "which step is p2574 needed for".
PART_OWNERS_QUERY = P + """SELECT DISTINCT ?pid ?g WHERE {
  GRAPH ?g { ?prod ap:productId ?pid ; ap:hasStep ?s . ?s ap:hasPartUsage ?u . ?u ap:part ?pt . ?pt ap:partNumber ?num }
  FILTER(LCASE(STR(?num)) = ?pn)
}"""

# Every usage of one part number: its products, steps, name as written, quantity and role (qa/partinfo.py).
PROFILE_QUERY = P + """SELECT ?pid ?g ?index ?op ?name ?qty ?role WHERE {
  GRAPH ?g { ?prod ap:productId ?pid ; ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op ;
             ap:hasPartUsage ?u . ?u ap:part ?pt . ?pt ap:partNumber ?num .
             OPTIONAL { ?u ap:partName ?name } OPTIONAL { ?u ap:quantity ?qty } OPTIONAL { ?u ap:role ?role } }
  FILTER(LCASE(STR(?num)) = ?pn)
} ORDER BY ?pid ?index"""

# Every operation, part and tool name: a kind word that stands in one is a part, not the product ("the hinge cup").
NAMES_QUERY = P + """SELECT DISTINCT ?name WHERE {
  GRAPH ?g { { ?s ap:operationName ?name } UNION { ?u ap:partName ?name } UNION { ?s ap:usesTool ?t . ?t rdfs:label ?name } }
}"""

# Every part number: the ones not shaped pNN ("S-dia-2-GQ0200001") are read as part numbers only where the knowledge base has them.
PART_NUMBERS_QUERY = P + """SELECT DISTINCT ?pn WHERE { GRAPH ?g { ?pt ap:partNumber ?pn } }"""

# Every step description: its words are the knowledge base's own (a typo is corrected to one of them).
DESCRIPTIONS_QUERY = P + """SELECT DISTINCT ?text WHERE { GRAPH ?g { ?s ap:hasPartUsage|ap:stepIndex ?x ; dcterms:description ?text } }"""

# The steps that wait for nothing (they can start at once) and the steps nothing waits for (?prod bound).
START_STEPS_QUERY = P + """SELECT ?s ?index ?op ?g WHERE {
  GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op . FILTER NOT EXISTS { ?s ap:predecessor ?x } }
} ORDER BY ?index"""
END_STEPS_QUERY = P + """SELECT ?s ?index ?op ?g WHERE {
  GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op . FILTER NOT EXISTS { ?y ap:predecessor ?s } }
} ORDER BY ?index"""

COUNT_QUERY = P + """SELECT (COUNT(DISTINCT ?s) AS ?n) WHERE { GRAPH ?g { ?prod ap:hasStep ?s } }"""

TIMES_QUERY = P + """SELECT ?s ?index ?op ?dur WHERE {
  GRAPH ?g { ?prod ap:hasStep ?s . ?s ap:stepIndex ?index ; ap:operationName ?op ; ap:duration ?dur }
} ORDER BY ?index"""

FEATURE_HEAD = P + "SELECT ?pid ?s ?index ?op ?how ?text ?g WHERE {\n  GRAPH ?g {\n    ?prod ap:productId ?pid ; ap:hasStep ?s .\n    ?s ap:stepIndex ?index ; ap:operationName ?op .\n"



def feature_query(n_words: int, with_type: bool) -> str:
    """The SPARQL for 'does X require Y' / 'which products require Y'.

    Structure depends only on how many words the feature has; the words themselves are
    bound as ?w1..?wn. The store filters coarsely (each word's stem is a substring of the
    text); the engine then keeps only texts where the words occur as a phrase
    (`phrase_pattern`). The FILTER sits in the outer group because that is where the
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
        '{ ?s ap:hasPartUsage ?u . ?u ap:part ?pt . ?pt ap:partNumber ?text . BIND("part number" AS ?how) }',
    ]
    return (
        FEATURE_HEAD
        + "    "
        + "\n    UNION ".join(branches)
        + "\n  }\n"
        + f'  FILTER(?how = "operation type" || ({match}))\n}} ORDER BY ?g ?pid ?index'
    )


def node(value: str) -> Term:
    """A store IRI as a binding; rdf.iri refuses anything that is not a plain IRI (a hostile server's reply)."""
    from assemplanner.knowledge.rdf import iri

    iri(value)
    return Term("uri", value)

