"""Grounded question answering, the KnowledgeAgent of the paper (§3.3), as a library.

    from assemplanner.knowledge.qa import answer
    a = answer(kb, "Which tools does prv1 need?")      # -> Answer; a.to_dict() is the stable JSON

The package, bottom up: `answer` (the result types), `facts` (what families read from the
store), `text`/`render`/`names` (words, sentences, operation names resolved against a
product's own steps), `grammar` + `grammar.json` (intents, slots and synonym tables, as data),
`parse` (question -> intent and slots), `queries` (SPARQL templates), one module per question
family (`steps`, `parts`, `times`, `features`), `compound` (a question that asks two, split in
two), `engine` (resolution and dispatch) and `llm`
(the model path over the retrieved context).
"""

from __future__ import annotations

from typing import Any

from assemplanner.knowledge.qa.answer import Answer, Evidence, QueryRun
from assemplanner.knowledge.qa.engine import QAEngine

__all__ = ["Answer", "Evidence", "QAEngine", "QueryRun", "answer", "answer_question"]


def answer(kb: Any, question: str, **kwargs: Any) -> Answer:
    """Answer one question from an open knowledge base (`model=`, `embedding_model=` as for QAEngine).

    For many questions keep one `QAEngine`: it caches the catalog and outlines.
    """
    return QAEngine(kb, **kwargs).ask(question)


answer_question = answer
