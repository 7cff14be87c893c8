"""What the question families read from the store: a product, its outline, a step with its usages and tools.

Also the two exceptions a family raises to end with a plain-words answer: `Unanswerable` (the
knowledge base cannot answer) and `NoSuchNeighbour` ("there is no next step": an answer).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

@dataclass
class Usage:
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
class StepData:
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
    usages: list[Usage] = field(default_factory=list)
    tools: list[str] = field(default_factory=list)
    triples: list[tuple[str, str, str]] = field(default_factory=list)


@dataclass
class ProductRef:
    id: str
    kind: str
    iri: str
    graph: str

    @property
    def label(self) -> str:
        return f"{self.kind} {self.id}" if self.kind and self.kind != "product" else f"product {self.id}"


@dataclass
class OutlineStep:
    iri: str
    index: int
    operation: str = ""
    code: Optional[str] = None
    op_type: Optional[str] = None
    line: Optional[int] = None


class Unanswerable(Exception):
    """The knowledge base cannot answer; `text` says why in plain words and names no part."""

    answerable = False

    def __init__(self, text: str):
        super().__init__(text)
        self.text = text


class NoSuchNeighbour(Unanswerable):
    """'There is no next step': a definite answer from the graph, not a gap in it."""

    answerable = True


