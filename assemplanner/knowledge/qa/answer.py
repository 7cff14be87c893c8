"""The answer types of the KnowledgeAgent (paper §3.3): what `answer(kb, question)` returns.

They sit below the engine, the question families and the LLM path, which all build them.
`Answer.to_dict()` is the stable JSON form (`assemplanner qa --json`, and what the planner
reads); its keys are documented in docs/qa.md and only ever added to.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.knowledge.store import bind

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

