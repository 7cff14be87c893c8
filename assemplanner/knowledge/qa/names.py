"""Operation names in the question's own words, resolved against the product's own steps."""

from __future__ import annotations

import re

from assemplanner.knowledge.qa.facts import OutlineStep
from assemplanner.knowledge.qa.text import canon, STOP, word_match


def match_operation(phrase: str, outline: list[OutlineStep]) -> list[OutlineStep]:
    """Steps whose operation the phrase names: exact name, name inside the phrase, all words, then type."""
    from assemplanner.knowledge.optypes import classify

    p = canon(phrase)
    if not p:
        return []
    exact = [s for s in outline if canon(s.operation) == p]
    if exact:
        return exact
    inside = [s for s in outline if canon(s.operation) and re.search(rf"(?:^| ){re.escape(canon(s.operation))}(?: |$)", p)]
    if inside:
        longest = max(len(canon(s.operation)) for s in inside)
        return [s for s in inside if len(canon(s.operation)) == longest]
    words = [w for w in p.split() if w not in STOP]
    if words:
        allw = [s for s in outline if all(any(word_match(w, o) for o in canon(s.operation).split()) for w in words)]
        if allw:
            return allw
    op_type = classify(phrase)
    if op_type not in ("other", "insertion"):
        return [s for s in outline if s.op_type == op_type]
    return []

