"""The direction of a question about the order of steps, read from its order words around the step it names.

"Which ops feed directly into bolt blade", "immediate predecessors of route wiring", "what does
mount blade adapter depend on": the grammar reads the common forms of "before / after step X";
these read the rest as slots. Each order word votes for a direction (grammar.json `order`):
some always ("predecessors" asks for what comes before), some by where they stand against the
step ("depends on X" asks for what comes after X, "X depends on" for what X waits for). One
direction or none: two directions ("before and after", "precedes ... follows") are refused.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Optional

from assemplanner.knowledge.qa import grammar


@lru_cache(maxsize=1)
def _tables() -> tuple[dict[str, "re.Pattern[str]"], list[tuple["re.Pattern[str]", str, str]]]:
    t = grammar.tables()["order"]
    fixed = {d: re.compile(grammar.alternation(t[d])) for d in ("previous", "next")}
    relative = [(re.compile(grammar.alternation(e["words"])), e["before_step"], e["after_step"]) for e in t["relative"]]
    return fixed, relative


@lru_cache(maxsize=1)
def words_pattern() -> "re.Pattern[str]":
    """Every order word, to take out of the words that name the step."""
    fixed, relative = _tables()
    return re.compile("|".join([p.pattern for p in fixed.values()] + [p.pattern for p, _, _ in relative]))


def votes(text: str, step_at: Optional[int]) -> Optional[set[str]]:
    """The directions the order words of `text` say around the step mention at `step_at`; None when a
    relative word cannot be placed ("depends on" with no step position)."""
    fixed, relative = _tables()
    said: set[str] = set()
    for pat, before_step, after_step in relative:
        for m in pat.finditer(text):
            if re.match(r"\s+(?:it|them|that|this)\b", text[m.end():]):
                said.add(before_step)  # "waiting on it": the pronoun is the step
            elif step_at is None:
                return None
            else:
                said.add(before_step if m.start() < step_at else after_step)
        text = pat.sub(lambda m: " " * len(m.group(0)), text)  # a relative phrase's words vote once
    said |= {d for d, pat in fixed.items() if pat.search(text)}
    return said


def direction(text: str, step_at: Optional[int]) -> Optional[str]:
    """'previous' or 'next' as the order words say; None if none or both."""
    said = votes(text, step_at)
    return said.pop() if said and len(said) == 1 else None


def mention_at(text: str, mention: str) -> int:
    """Where a step mention starts in the question, past order and joining words the grammar took into it
    ("and follow grease spindle" starts at "grease"); -1 when it is not there."""
    at = text.find(mention)
    if at < 0:
        return at
    blank = words_pattern().sub(lambda m: " " * len(m.group(0)), mention)
    m = re.search(r"\b(?!(?:and|or|the|a|an|to|of|then)\b)[a-z0-9]", blank)
    return at + (m.start() if m else 0)


# ---------------------------------------------------------------------------- yes/no: two steps (qa/sequence.py)

@lru_cache(maxsize=1)
def check_tables() -> dict[str, "re.Pattern[str]"]:
    t = grammar.tables()["sequence"]
    return {k: re.compile(grammar.alternation(t[k])) for k in ("before", "after", "either", "possible", "direct", "confirm")}


def check_word(low: str) -> Optional[re.Match]:
    """The first order word of a yes/no question about two steps, or None."""
    t = check_tables()
    hits = [m for k in ("either", "before", "after") if (m := t[k].search(low))]
    return min(hits, key=lambda m: m.start()) if hits else None


def _yes_no_body(low: str) -> Optional[str]:
    """The question after a confirm phrase ("is it correct that", "can you confirm") or a leading product
    phrase ("on spa7, does ..."), when it asks yes or no; else None."""
    t = check_tables()
    if t["confirm"].match(low):
        return t["confirm"].sub(" ", low, count=1).strip()
    lead = r"^(?:on|for|in|at|with)\s+(?:the\s+)?[\w-]+{}\s*[,:-]?\s+"
    second = r"\s+(?!(?:what|which|how|when|where|who|why)\b)[\w-]+"
    topic = r"^(?:(?:on|for|in|at|with)\s+(?:the\s+)?)?[\w-]+(?:\s+[\w-]+){0,3}?\s*(?:[,:/]|\s-)\s+"  # "sdc4 - can ...", "valve head: does ...", "on the toilet roll holder, must ..."
    code = r"^[a-z]+-?\d+[a-z0-9-]*\s+"  # "gbn5 can i fit the flame sensor before ..."
    for text in (low, re.sub(lead.format(""), "", low, count=1), re.sub(lead.format(second), "", low, count=1),
                 re.sub(topic, "", low, count=1), re.sub(code, "", low, count=1)):
        if grammar.cue("yes_no").match(text):
            return text
    return low if t["either"].search(low) else None


def asks_check(low: str) -> bool:
    """A yes/no question (or "is A before or after B") about the order of two steps."""
    body = _yes_no_body(low)
    m = check_word(body) if body else None
    if m is None or re.match(r"(?:is|are)\s+there\b", body):
        return False  # "is there anything left to do after the air blow": the steps after it
    left, right = body[:m.start()], body[m.end():]
    # a step on each side: by number or code, or content words
    return all(re.search(r"[a-z]{3,}|\d", side) for side in (left, right))


def asks_end(low: str) -> Optional[str]:
    """'first' or 'last' when a yes/no question asks whether a step is the first or the last one
    ("is it correct that volume calibration is the last thing done", "does work on idr2 start by fitting the glass")."""
    body = _yes_no_body(low)
    if not body or check_word(body) or not grammar.cue("end_check").search(body):
        return None
    ends = [e for e in ("first", "last") if grammar.has("slots", e, body)]
    return ends[0] if len(ends) == 1 else None
