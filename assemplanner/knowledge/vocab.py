"""The AssemPlanner RDF vocabulary (documented in vocab.ttl beside this module) and IRI minting.

IRIs are minted deterministically from product IDs, part numbers and tool names, so the
same part mentioned in two documents is one node: ingesting a document adds its nodes and
edges to the graph (the paper's incremental merge, V_{t+1} = V_t ∪ V', E_{t+1} = E_t ∪ E').
Each document's triples live in their own named graph, so replacing or removing a document
touches nothing else.
"""

from __future__ import annotations

import re
import unicodedata
from urllib.parse import quote, unquote

NS = "https://assemplanner.org/ns#"
ID = "https://assemplanner.org/id/"
GRAPH = "https://assemplanner.org/graph/"

RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
XSD = "http://www.w3.org/2001/XMLSchema#"
PROV = "http://www.w3.org/ns/prov#"
DCTERMS = "http://purl.org/dc/terms/"

PREFIXES = {
    "ap": NS,
    "rdf": RDF,
    "rdfs": RDFS,
    "xsd": XSD,
    "prov": PROV,
    "dcterms": DCTERMS,
}

SPARQL_PREFIXES = "".join(f"PREFIX {p}: <{iri}>\n" for p, iri in PREFIXES.items())

# Roles as IRIs (ap:BasePart is the paper's "reference part").
ROLE_IRIS = {
    "base": NS + "BasePart",
    "assembly": NS + "AssemblyPart",
    "tooling": NS + "Tooling",
    "product": NS + "ProductRole",
}
ROLE_FROM_IRI = {v: k for k, v in ROLE_IRIS.items()}


def slug(text: str) -> str:
    """A stable IRI path segment: NFKC, case-folded, runs of spaces/underscores as '-', percent-encoded."""
    text = unicodedata.normalize("NFKC", text).strip().casefold()
    text = re.sub(r"[\s_]+", "-", text)
    return quote(text, safe="-.~")


def product_iri(product_id: str) -> str:
    return f"{ID}product/{slug(product_id)}"


def step_iri(product_id: str, index: int) -> str:
    return f"{product_iri(product_id)}/step/{index}"


def usage_iri(product_id: str, index: int, k: int) -> str:
    return f"{step_iri(product_id, index)}/usage/{k}"


def part_iri(part_number: str) -> str:
    return f"{ID}part/{slug(part_number)}"


def tool_iri(name: str) -> str:
    return f"{ID}tool/{slug(name)}"


def document_iri(name: str) -> str:
    return f"{ID}document/{quote(name, safe='-._~')}"


def graph_iri(name: str) -> str:
    """The named graph that holds one document's triples."""
    return f"{GRAPH}{quote(name, safe='-._~')}"


def document_name_from_graph(iri: str) -> str | None:
    return unquote(iri[len(GRAPH):]) if iri.startswith(GRAPH) else None
