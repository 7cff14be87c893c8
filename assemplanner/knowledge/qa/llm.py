"""The LLM path of the KnowledgeAgent (paper §3.3): retrieved context + question -> grounded answer.

The context is what the knowledge graph says, numbered so the model can cite it: the
embedded engine's own result and evidence triples (its SPARQL answer), then the two-layer
retrieval (retrieval.py, eq. 5-6: vector hits and their one-hop subgraph), each line with
its source document and line. The model answers in JSON (answer, cited line numbers,
whether the context answers the question); a reply that cites lines that do not exist or
names a part number the context does not contain is sent back (the gateway's bounded
re-ask), so the model cannot invent parts. All model traffic goes through assemplanner.llm.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any, Optional

from assemplanner.knowledge.qa.answer import Answer, Evidence, QueryRun
from assemplanner.knowledge.retrieval import short_iri, source_note

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine

PART_ID = re.compile(r"\bp\d+\b", re.IGNORECASE)

ANSWER_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["answer", "citations", "answerable"],
    "properties": {
        "answer": {"type": "string", "minLength": 1},
        "citations": {"type": "array", "items": {"type": "integer", "minimum": 1}},
        "answerable": {"type": "boolean"},
    },
    "additionalProperties": False,
}

SYSTEM = """You are the KnowledgeAgent of an assembly-planning system. Answer the user's question about
assembly processes using ONLY the numbered context lines, which come from the plant's knowledge graph
(each line ends with its source document and line). Rules:
- Never invent a step, part, part number, tool, role or time that the context does not state.
- If the context does not answer the question, say so plainly in one sentence, set "answerable" to false,
  and name no part.
- Cite the numbers of the context lines your answer rests on in "citations".
- Keep the answer to a few sentences; give part numbers (like p44) exactly as the context writes them."""


def build_context(engine: "QAEngine", question: str, embedded: Answer) -> tuple[list[str], list[Any], Any]:
    """Numbered context lines, the evidence object behind each line, and the retrieval result."""
    lines: list[str] = []
    sources: list[Any] = []
    if embedded.intent not in ("unknown", "rejected") and embedded.text:
        lines.append(f"knowledge-graph query result: {embedded.text}")
        sources.append(None)
    for ev in embedded.evidence[:40]:
        lines.append(f"{short_iri(ev.subject)} {ev.predicate} {ev.object}{source_note(ev.document, ev.line)}")
        sources.append(ev)
    seeds = [t["iri"] for t in embedded.entities.get("target_steps", [])]
    seeds += [e["iri"] for key in ("step", "product") if isinstance(e := embedded.entities.get(key), dict) and e.get("iri")]
    result = engine.retriever().retrieve(question, seeds=seeds)
    for h in result.hits:
        lines.append(f"{h.item.kind} {short_iri(h.item.iri)}: {h.item.text}{source_note(h.item.document, h.item.line)}")
        sources.append(Evidence(h.item.iri, "retrieval:hit", h.item.text, h.item.document, h.item.line))
    for t in result.triples[:60]:
        lines.append(f"{short_iri(t.subject)} {t.predicate} {short_iri(t.object)}{source_note(t.document, t.line)}")
        sources.append(Evidence(t.subject, t.predicate, t.object, t.document, t.line))
    return [f"[{i}] {line}" for i, line in enumerate(lines, start=1)], sources, result


def answer_with_model(engine: "QAEngine", question: str, embedded: Answer) -> Answer:
    if embedded.intent == "rejected":
        return embedded  # a query posing as a question goes nowhere, not even to a model
    client = engine.llm_client()
    if client is None:
        return embedded
    context, sources, retrieval = build_context(engine, question, embedded)
    context_text = "\n".join(context)
    known_ids = {m.lower() for m in PART_ID.findall(context_text)}

    def check(data: Any) -> Optional[str]:
        bad = [c for c in data.get("citations", []) if not 1 <= c <= len(context)]
        if bad:
            return f"citations {bad} are not context line numbers (1..{len(context)})"
        invented = sorted({m.lower() for m in PART_ID.findall(data["answer"])} - known_ids)
        if invented:
            return f"the answer names part numbers the context does not contain: {', '.join(invented)}"
        return None

    messages = [
        {"role": "system", "content": SYSTEM},
        {"role": "user", "content": f"Context:\n{context_text}\n\nQuestion: {question}"},
    ]
    reply = client.complete_json(messages, ANSWER_SCHEMA, check=check)  # ExternalError names the model
    data = reply.data
    cited = [sources[c - 1] for c in data["citations"] if sources[c - 1] is not None]
    answer = Answer(
        question=question,
        text=data["answer"].strip(),
        answerable=bool(data["answerable"]),
        intent=embedded.intent,
        entities=embedded.entities,
        queries=list(embedded.queries) + [QueryRun(q, b, n) for q, b, n in retrieval.queries],
        evidence=cited,
        retrieval={**retrieval.to_dict(), "context": context, "citations": data["citations"]},
        engine="llm",
        model=reply.model,
        notes=list(embedded.notes) + ([f"embedded engine: {embedded.text}"] if embedded.text else []),
    )
    answer.entities = {**embedded.entities, "usage": reply.usage, "cached": reply.cached}
    return answer
