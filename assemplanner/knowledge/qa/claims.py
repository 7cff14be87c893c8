"""A figure the writer asks to have checked: "does HJK4 consist of five steps?", "is the total work content of
HJT9 570 seconds?", "does step 6 take one minute?", "does CLC5 need more than 4 tools?".

The claim is read as the question that gives the figure ("how many steps does hjk4 consist of", "how long is
the total work content of hjt9"), asked of the engine as any other question, and its figure compared with the
claimed one: "Yes: ..." or "No: ...", with the stated figure. Answered only when the question that gives the
figure is answered with one figure (a step count, a step's or the product's time, a count of tools or parts);
else the claim is left to the rest of the engine, which refuses what it cannot read.
"""

from __future__ import annotations

import re
from typing import Callable, Optional

from assemplanner.knowledge.qa import focus
from assemplanner.knowledge.qa.answer import Answer
from assemplanner.knowledge.qa.parse import CARDINALS

_YES_NO = re.compile(r"^(?:(?:on|for|in)\s+[\w./-]+\s*,\s*|[\w./-]+\s*[:,-]\s*)?"
                     r"(?:(?:is\s+it|am\s+i)\s+(?:true|correct|right)\s+(?:that|in\s+saying\s+that)\s+|(?:does|do|did|is|are|has|have|will|would|can)\b)")
_NUMBER = r"(?P<n>\d+(?:[.,]\d+)?|" + "|".join(sorted(CARDINALS, key=len, reverse=True)) + r"|an?|half\s+an?)"
_TIME_UNITS = {"s": 1, "sec": 1, "secs": 1, "second": 1, "seconds": 1, "min": 60, "mins": 60, "minute": 60, "minutes": 60,
               "h": 3600, "hr": 3600, "hrs": 3600, "hour": 3600, "hours": 3600}
_COUNTED = r"(?:process\s+|assembly\s+|work\s+|different\s+|distinct\s+|separate\s+)?(?:steps|operations|ops|stages|tasks|tools|parts|components|part\s+numbers)"
_HOW = {  # how the figure compares with the claimed one, by the words before it
    "more than": lambda f, c: f > c, "over": lambda f, c: f > c, "above": lambda f, c: f > c, "longer than": lambda f, c: f > c,
    "greater than": lambda f, c: f > c, "less than": lambda f, c: f < c, "fewer than": lambda f, c: f < c,
    "under": lambda f, c: f < c, "below": lambda f, c: f < c, "shorter than": lambda f, c: f < c,
    "at least": lambda f, c: f >= c, "no less than": lambda f, c: f >= c, "at most": lambda f, c: f <= c,
    "no more than": lambda f, c: f <= c, "up to": lambda f, c: f <= c,
}
_HOW_WORDS = "|".join(sorted((re.escape(k).replace(r"\ ", r"\s+") for k in _HOW), key=len, reverse=True))
_CLAIM = re.compile(
    rf"(?:\b(?:a|an|the)\s+(?:duration|time|cycle\s+time|total|length)\s+of\s+|\b(?:exactly|only|just|precisely)\s+|\b(?P<how>{_HOW_WORDS})\s+)?"
    rf"(?<!step\s)(?<!op\s)(?<!operation\s)\b(?!as\b){_NUMBER}(?:-step\b(?P<steps>)|\s*(?:(?P<unit>{'|'.join(sorted(_TIME_UNITS, key=len, reverse=True))})\b|(?P<counted>{_COUNTED})\b"
    rf"|(?<=\d|[a-z])\s+(?P<thing>(?!(?:of|for|in|on|to|at|and|or|the|a|an)\b)(?:[a-z][a-z0-9.-]*\s+){{0,2}}"
    rf"(?!(?:takes|needs|uses|has|does|is|goes|gets|was|lasts)\b)[a-z][a-z-]*s)\b))")
_VAGUE = re.compile(r"\b(?:about|around|roughly|approximately|approx|nearly|almost|some|or\s+so)\s+(?:\d|[a-z]+\s+(?:s|sec|seconds|min|minutes|steps|tools|parts)\b)")
_FIGURED = ("count", "duration", "total_time", "quantity")


def _value(said: str) -> float:
    said = re.sub(r"\s+", " ", said)
    if said in ("a", "an"):
        return 1.0
    if said.startswith("half"):
        return 0.5
    return float(CARDINALS[said]) if said in CARDINALS else float(said.replace(",", "."))


def checked(question: str, low: str, ask: Callable[[str], Answer]) -> Optional[Answer]:
    """The claim's answer, or None when `low` (the normalised question) claims no one figure the engine can check."""
    low = re.sub(r"^(?:please\s+)?(?:confirm|verify|check)\s*(?:that|whether|if)?\s*[:,-]?\s*(?:is\s+it\s+(?:true|correct|right)\s+that\s+)?",
                 "is it correct that ", low) if re.match(r"(?:please\s+)?(?:confirm|verify)\b", low) else low  # "please confirm: op 40 takes 94 s?"
    low = focus.claim(low) or low  # "fitting the stem o-ring takes 124 s, right?"
    if (focused := focus.focus(low)).startswith("is it correct that"):
        low = focused  # "someone wrote 85 s for tightening the lock nut on prv1. is that right?"
    if not _YES_NO.match(low) or _VAGUE.search(low):
        return None
    claims = list(_CLAIM.finditer(low))
    if len(claims) != 1:
        return None
    m = claims[0]
    rest = (low[:m.start()] + " " + low[m.end():]).strip(" ?.!")
    rest = re.sub(r"\b(?:is\s+it|am\s+i)\s+(?:true|correct|right)\s+(?:that|in\s+saying\s+that)\s+", "", rest)
    # "someone wrote 85 s for tightening the lock nut": what was written down is the claim
    rest = re.sub(r"\b(?:someone|somebody|they|he|she|the\s+[a-z]+)\s+(?:wrote|writes|says|said|put|noted|has|had|entered)\s+(?:down\s+)?(?:for\s+)?", "", rest)
    rest = re.sub(r"\s+(?:given|listed|stated|shown|specified|put\s+down|written|set|entered)\s+as\s*$", "", rest)  # "is step 2 given as 75 seconds"
    rest = re.sub(r"\s+(?:is|are)\s+(?:rated|timed|allowed|given|booked|planned|budgeted)(?:\s+(?:at|for))?\s*$", " takes", rest)  # "is rated at 58 seconds"
    if m.group("steps") is not None:  # "is cn16 an 8-step process"
        rest = re.sub(r"\b(?:an?|the)\s+(process|routing|build|assembly|job|sequence)\b", r"\1", rest)
        claimed, inner = _value(m.group("n")), f"how many steps {rest}?"
        return _compared(question, m, claimed, inner, ask)
    if m.group("unit"):
        claimed = _value(m.group("n")) * _TIME_UNITS[m.group("unit")]
        if took := re.match(r"^(.+?)\s+(?:takes?|lasts?|needs?|is|are)\s*$", rest):  # "step 7 of obc4 takes (two minutes)"
            inner = f"how long does {took.group(1)} take?"
        else:
            inner = f"how long {rest}?"
    elif m.group("thing") and m.group("n") not in ("a", "an") and not m.group("n").startswith("half"):
        claimed, inner = _value(m.group("n")), f"how many {m.group('thing')} {rest}?"  # "does cm12 require 12 positioning springs"
    elif m.group("counted"):
        counted = m.group("counted").split()[-1]
        distinct = counted == "parts" and re.match(r"(?:different|distinct|separate)\b", m.group("counted")) or m.group("counted").endswith("part numbers")
        counted = "parts" if counted in ("components", "numbers") else "steps" if counted in ("operations", "ops", "stages", "tasks") else counted
        claimed, inner = _value(m.group("n")), f"how many {counted} {rest}?"
        if distinct:  # "exactly eight distinct parts", "9 part numbers": the count of numbers, not of pieces
            return _compared(question, m, claimed, inner, ask, key="numbers")
    else:
        return None
    return _compared(question, m, claimed, inner, ask)


def _compared(question: str, m: re.Match[str], claimed: float, inner: str, ask: Callable[[str], Answer],
              key: str = "figure") -> Optional[Answer]:
    found = ask(inner)
    figure = found.entities.get(key, found.entities.get("figure"))
    if not found.answerable or found.intent not in _FIGURED or figure is None:
        return None
    holds = _HOW[re.sub(r"\s+", " ", m.group("how"))](figure, claimed) if m.group("how") else abs(figure - claimed) < 1e-6
    return Answer(question=question, text=f"{'Yes' if holds else 'No'}: {found.text}", answerable=True, intent="figure_check",
                  entities={"claimed": claimed, "figure": figure, "holds": holds, "checked": found.entities},
                  queries=found.queries, evidence=found.evidence,
                  notes=[f"the claimed figure ({m.group(0).strip()}) checked against the answer to \"{inner}\""] + found.notes)
