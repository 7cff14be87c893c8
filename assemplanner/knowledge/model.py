"""The document model: what every reader produces and what the RDF mapping consumes.

A process document holds one or more products; a product is an ordered list of steps;
a step names an operation, tools and part usages (a part, a quantity and a role).
Readers (one per layout) fill these dataclasses; `check_document` rejects what cannot be
trusted (unknown predecessor, precedence cycle, empty product) with file:line diagnostics;
`assemplanner.knowledge.rdf` turns a checked document into triples.

JSON in and out goes through `to_dict` / `from_dict` and `DOCUMENT_SCHEMA` (the JSON and
YAML readers and the LLM extractor use the same schema).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Iterable, Optional

from assemplanner.errors import InputError

# Roles a part can play in a step (the paper's "reference part" is the base part).
ROLES = ("base", "assembly", "tooling", "product")

ROLE_LABELS = {
    "base": "base (reference) part",
    "assembly": "assembly part",
    "tooling": "tooling",
    "product": "product",
}


@dataclass
class PartUsage:
    """One part as one step uses it.

    `name` is the name the step gives it ("insulator core"); `part_number` is None when the
    document names the part without one ("the socket parts", "previous step assembly").
    """

    name: str
    part_number: Optional[str] = None
    quantity: Optional[float] = None
    role: Optional[str] = None
    previous_assembly: bool = False  # "the previous step assembly": the work piece so far

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        return {k: v for k, v in d.items() if v not in (None, False)}


@dataclass
class Step:
    index: int  # 1-based position in the document
    operation: str  # operation name, e.g. "Install socket part"
    description: str = ""
    op_code: Optional[str] = None  # e.g. "op 60", when the document numbers operations
    op_type: str = "other"  # normalized, see assemplanner.knowledge.optypes
    duration: Optional[float] = None  # seconds
    predecessors: Optional[list[int]] = None  # explicit predecessors (step indices); None = not given
    tools: list[str] = field(default_factory=list)
    parts: list[PartUsage] = field(default_factory=list)
    line: Optional[int] = None  # 1-based source line
    text: str = ""  # the step as written in the document
    # Where in a document without lines: "HC2!A5" (sheet and cell), "page 2 line 7", "paragraph 12".
    location: Optional[str] = None

    @property
    def where(self) -> Optional[str]:
        return self.location or (str(self.line) if self.line else None)

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"index": self.index, "operation": self.operation}
        for key in ("description", "op_code", "op_type", "duration", "predecessors", "line", "location", "text"):
            value = getattr(self, key)
            if value not in (None, "", []):
                d[key] = value
        if self.tools:
            d["tools"] = list(self.tools)
        if self.parts:
            d["parts"] = [p.to_dict() for p in self.parts]
        return d


@dataclass
class Product:
    id: str  # product ID as the document writes it, e.g. "cm1", "prv1"
    kind: str = "product"  # "connector", "check valve", ...
    title: Optional[str] = None  # the heading, e.g. "Assembly process for connector cm1"
    steps: list[Step] = field(default_factory=list)
    line: Optional[int] = None
    location: Optional[str] = None  # as Step.location
    # Where the reader had to choose between two readings of the product's name (kb validate warns).
    notes: list[str] = field(default_factory=list)

    @property
    def where(self) -> Optional[str]:
        return self.location or (str(self.line) if self.line else None)

    @property
    def explicit_precedence(self) -> bool:
        return any(s.predecessors for s in self.steps)

    def precedence(self) -> list[tuple[int, int]]:
        """(before, after) pairs: the explicit graph if the document gives one, else document order."""
        if self.explicit_precedence:
            return [(p, s.index) for s in self.steps for p in (s.predecessors or [])]
        return [(a.index, b.index) for a, b in zip(self.steps, self.steps[1:])]

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"id": self.id, "kind": self.kind}
        if self.title:
            d["title"] = self.title
        if self.line is not None:
            d["line"] = self.line
        if self.location:
            d["location"] = self.location
        if self.notes:
            d["notes"] = list(self.notes)
        d["steps"] = [s.to_dict() for s in self.steps]
        return d


@dataclass
class Document:
    name: str  # the document's key in the knowledge base (its file name)
    source: str  # where it was read from
    reader: str  # which reader produced it ("numbered", "prose", "markdown", ...)
    sha256: str = ""
    products: list[Product] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "source": self.source,
            "reader": self.reader,
            "sha256": self.sha256,
            "products": [p.to_dict() for p in self.products],
        }


# ---------------------------------------------------------------------------- JSON schema

DOCUMENT_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "AssemPlanner process document",
    "type": "object",
    "required": ["products"],
    "properties": {
        "products": {
            "type": "array",
            "minItems": 1,
            "items": {
                "type": "object",
                "required": ["id", "steps"],
                "properties": {
                    "id": {"type": "string", "minLength": 1},
                    "kind": {"type": "string"},
                    "title": {"type": "string"},
                    "steps": {
                        "type": "array",
                        "minItems": 1,
                        "items": {
                            "type": "object",
                            "required": ["operation"],
                            "properties": {
                                "index": {"type": "integer", "minimum": 1},
                                "operation": {"type": "string", "minLength": 1},
                                "description": {"type": "string"},
                                "op_code": {"type": ["string", "null"]},
                                "op_type": {"type": "string"},
                                "duration": {"type": ["number", "null"], "minimum": 0},
                                "predecessors": {
                                    "type": ["array", "null"],
                                    "items": {"type": "integer", "minimum": 1},
                                },
                                "tools": {"type": "array", "items": {"type": "string"}},
                                "parts": {
                                    "type": "array",
                                    "items": {
                                        "type": "object",
                                        "required": ["name"],
                                        "properties": {
                                            "name": {"type": "string"},
                                            "part_number": {"type": ["string", "null"]},
                                            "quantity": {"type": ["number", "null"]},
                                            "role": {"enum": [*ROLES, None]},
                                            "previous_assembly": {"type": "boolean"},
                                        },
                                        "additionalProperties": False,
                                    },
                                },
                                "line": {"type": ["integer", "null"]},
                                "location": {"type": ["string", "null"]},
                                "text": {"type": "string"},
                            },
                            "additionalProperties": False,
                        },
                    },
                    "line": {"type": ["integer", "null"]},
                    "location": {"type": ["string", "null"]},
                    "notes": {"type": "array", "items": {"type": "string"}},
                },
                "additionalProperties": False,
            },
        },
        "name": {"type": "string"},
        "source": {"type": "string"},
        "reader": {"type": "string"},
        "sha256": {"type": "string"},
    },
    "additionalProperties": False,
}


def products_from_dict(data: dict[str, Any], where: str) -> list[Product]:
    """Build products from a dict that follows DOCUMENT_SCHEMA; raise InputError naming `where`."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(DOCUMENT_SCHEMA)
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        path = "/".join(str(p) for p in err.absolute_path) or "(top level)"
        raise InputError(f"does not follow the document schema at {path}: {err.message}", where)
    from assemplanner.knowledge.optypes import classify

    products = []
    for p in data["products"]:
        steps = []
        for i, s in enumerate(p["steps"], start=1):
            parts = [PartUsage(**u) for u in s.get("parts", [])]
            steps.append(
                Step(
                    index=s.get("index", i),
                    operation=s["operation"].strip(),
                    description=s.get("description", ""),
                    op_code=s.get("op_code"),
                    op_type=s.get("op_type") or classify(s["operation"], s.get("description", "")),
                    duration=s.get("duration"),
                    predecessors=s.get("predecessors"),
                    tools=list(s.get("tools", [])),
                    parts=parts,
                    line=s.get("line"),
                    text=s.get("text", ""),
                    location=s.get("location"),
                )
            )
        products.append(
            Product(
                id=p["id"].strip(), kind=p.get("kind", "product"), title=p.get("title"), steps=steps, line=p.get("line"),
                location=p.get("location"), notes=list(p.get("notes", [])),
            )
        )
    return products


# ---------------------------------------------------------------------------- checks


def check_document(doc: Document) -> None:
    """Reject a document that cannot be trusted. Raises InputError with 'file:line'."""
    if not doc.products:
        raise InputError("no product found (expected a heading such as 'Assembly process for connector cm1')", doc.source)
    seen: dict[str, Product] = {}
    for product in doc.products:
        where = _where(doc, product.where)
        if not product.id:
            raise InputError("a product has no ID", where)
        if product.id.lower() in seen:
            raise InputError(f"product {product.id} appears twice in the document", where)
        seen[product.id.lower()] = product
        if not product.steps:
            raise InputError(f"product {product.id} has no steps", where)
        indices = [s.index for s in product.steps]
        if len(set(indices)) != len(indices):
            dup = next(i for i in indices if indices.count(i) > 1)
            step = [s for s in product.steps if s.index == dup][1]
            raise InputError(f"product {product.id} numbers two steps {dup}", _where(doc, step.where))
        codes: dict[str, Step] = {}
        for step in product.steps:
            if step.op_code:
                key = step.op_code.strip().casefold()
                if key in codes:
                    first = codes[key]
                    raise InputError(
                        f"operation code {step.op_code} of {product.id} is given twice (steps {first.index} and "
                        f"{step.index}{', ' + _at(first) if first.where else ''}); each operation needs its own code",
                        _where(doc, step.where),
                    )
                codes[key] = step
        known = set(indices)
        for step in product.steps:
            swhere = _where(doc, step.where)
            if not step.operation.strip():
                raise InputError(f"step {step.index} of {product.id} has no operation", swhere)
            for p in step.predecessors or []:
                if p not in known:
                    raise InputError(
                        f"step {step.index} of {product.id} comes after step {p}, which does not exist", swhere
                    )
                if p == step.index:
                    raise InputError(f"step {step.index} of {product.id} comes after itself", swhere)
            if step.duration is not None and step.duration < 0:
                raise InputError(f"step {step.index} of {product.id} has a negative time", swhere)
            for usage in step.parts:
                if usage.role is not None and usage.role not in ROLES:
                    raise InputError(f"unknown part role {usage.role!r} (expected one of {', '.join(ROLES)})", swhere)
        cycle = find_cycle(product.precedence())
        if cycle:
            step = min((s for s in product.steps if s.index in cycle), key=lambda s: (s.line or 0, s.index))
            path = " -> ".join(str(i) for i in cycle)
            raise InputError(f"precedence cycle in {product.id}: steps {path}", _where(doc, step.where))


def find_cycle(edges: Iterable[tuple[int, int]]) -> Optional[list[int]]:
    """A cycle in the directed graph as a closed list of nodes, or None (iterative DFS)."""
    graph: dict[int, list[int]] = {}
    for a, b in edges:
        graph.setdefault(a, []).append(b)
        graph.setdefault(b, [])
    colour = dict.fromkeys(graph, 0)  # 0 new, 1 on stack, 2 done
    for root in graph:
        if colour[root]:
            continue
        stack = [(root, iter(graph[root]))]
        path = [root]
        colour[root] = 1
        while stack:
            node, children = stack[-1]
            child = next(children, None)
            if child is None:
                stack.pop()
                path.pop()
                colour[node] = 2
            elif colour[child] == 1:
                return path[path.index(child):] + [child]
            elif colour[child] == 0:
                colour[child] = 1
                stack.append((child, iter(graph[child])))
                path.append(child)
    return None


def _where(doc: Document, where: Optional[object]) -> str:
    return f"{doc.source}:{where}" if where else doc.source


def _at(step: Step) -> str:
    return f"line {step.where}" if step.location is None else f"at {step.where}"
