"""Reading a planning instruction: which product, how many units, how many stations, what cycle time.

"assemble one valve", "a pressure reducing valve", "prv1", "connector cm3", "the ball valve
BV40 on 6 stations", "20 units of cm1, cycle time 250 s". The product is resolved against the
knowledge base's own catalogue: an exact product ID wins; otherwise the product kinds the
words name ("valve" names every kind ending in "valve"; the longest kind named wins). Anything
that leaves more than one candidate, or none, is an error listing the candidates: the planner
never guesses a product.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

from assemplanner.errors import InputError

NUMBER_WORDS = {
    "a": 1, "an": 1, "one": 1, "single": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "dozen": 12, "fifteen": 15, "twenty": 20,
    "thirty": 30, "fifty": 50, "hundred": 100,
}
_NUM = r"(\d+|" + "|".join(sorted(NUMBER_WORDS, key=len, reverse=True)) + r")"
_STATIONS = re.compile(rf"\b(?:on|with|using|across|over|in)?\s*{_NUM}\b\s*(?:work\s*)?stations?\b"
                       r"|\bstations?\s*[:=]?\s*(\d+)\b", re.I)
_CYCLE = re.compile(r"\b(?:cycle|takt)(?:[\s-]*time)?\s*(?:of|=|:|<=|≤|at\s+most|under|below|within|max(?:imum)?)?\s*"
                    r"(\d+(?:\.\d+)?(?:e[+-]?\d+)?)\s*(s|sec|secs|seconds?|min|mins|minutes?)?\b"
                    r"|\bct\s*[:=]?\s*(\d+(?:\.\d+)?(?:e[+-]?\d+)?)\s*(s|sec|seconds?|min|minutes?)?\b", re.I)
# A duration the words do not tie to the cycle time ("in 100 s", "within 2 minutes") is refused,
# never ignored and never read as a quantity: it could mean the cycle time, the flow time or a deadline.
_LOOSE_TIME = re.compile(rf"\b(?:(?:in|within|under|below|at\s+most|every|per|each|for|by)\s+)?{_NUM}(?:\.\d+)?\s*"
                         r"(?:s|secs?|seconds?|min|mins|minutes?|h|hrs?|hours?)\b", re.I)
_QUANTITY = re.compile(rf"\b{_NUM}\b\s*(?:x\s+|units?\b|pieces?\b|pcs\b|items?\b)?", re.I)
MAX_QUANTITY = 1_000_000


@dataclass
class Instruction:
    text: str
    product: str  # the product ID as the knowledge base writes it
    quantity: int = 1
    stations: Optional[int] = None
    cycle_time: Optional[float] = None
    matched: str = ""  # what in the words named the product
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"text": self.text, "product": self.product, "quantity": self.quantity, "stations": self.stations,
                "cycle_time": self.cycle_time, "matched": self.matched}


def _number(token: str) -> int:
    return int(token) if token.isdigit() else NUMBER_WORDS[token.lower()]


def _words(text: str) -> list[str]:
    return [_singular(w) for w in re.findall(r"[a-z0-9]+", text.lower())]


def _singular(word: str) -> str:
    if len(word) > 3 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith("s") and not word.endswith("ss"):
        return word[:-1]
    return word


# Words that may stand before a product's kind without naming another kind ("assemble one valve").
_FILLER = set(NUMBER_WORDS) | {
    "the", "this", "that", "these", "those", "some", "our", "my", "new", "assemble", "build", "make", "plan",
    "produce", "manufacture", "of", "for", "me", "please", "unit", "piece", "pc", "x", "batch", "complete",
    "full", "whole", "another", "more", "each", "every", "to", "and", "then", "line", "and",
}


def _named(words: list[str], kind: list[str], n: int) -> bool:
    """Whether the last n words of `kind` stand in `words` without a modifier the kind lacks.

    "check valve" must not name a "pressure reducing valve": the word before the matched
    head is either filler, a number, or the kind's own word.
    """
    phrase = kind[-n:]
    for i in range(len(words) - n + 1):
        if words[i:i + n] != phrase:
            continue
        before = words[i - 1] if i > 0 else None
        if before is None or before in _FILLER or before.isdigit() or n == len(kind):
            return True
    return False


def resolve_product(text: str, catalogue: Sequence[dict[str, Any]]) -> tuple[str, str]:
    """(product ID, the words that named it) for the product the text names; InputError otherwise.

    `catalogue` is `KnowledgeBase.products()`: dicts with "id" and "kind".
    """
    if not catalogue:
        raise InputError("the knowledge base holds no products; ingest process documents first (assemplanner kb ingest)")
    tokens = {t.lower() for t in re.findall(r"[A-Za-z0-9][A-Za-z0-9._-]*", text)}
    by_id = [p for p in catalogue if p["id"].lower() in tokens]
    if len(by_id) == 1:
        return by_id[0]["id"], by_id[0]["id"]
    if len(by_id) > 1:
        raise InputError(f"the instruction names several products ({', '.join(p['id'] for p in by_id)}); plan one at a time")
    words = _words(text)
    # A product ID the knowledge base does not have ("ball valve BV40" with no bv40): never
    # fall back to the kind, which would plan a different product.
    id_like = [t for t in re.findall(r"\b(?=[A-Za-z0-9-]*\d)(?=[A-Za-z0-9-]*[A-Za-z])[A-Za-z0-9-]{2,}\b", text)
               if not re.fullmatch(r"\d+(?:s|sec|min|x)?", t, re.I)]
    best = 0
    found: list[dict[str, Any]] = []
    for p in catalogue:
        kind = _words(p.get("kind") or "")
        score = 0
        # The whole kind ("pressure reducing valve") or its head noun ("valve").
        for n in range(len(kind), 0, -1):
            if _named(words, kind, n):
                score = n
                break
        if score > best:
            best, found = score, [p]
        elif score == best and score > 0:
            found.append(p)
    if id_like:
        hint = _near(id_like[0], catalogue)
        raise InputError(f"the knowledge base has no product {id_like[0]!r}{hint}")
    if len(found) == 1:
        return found[0]["id"], found[0].get("kind") or found[0]["id"]
    if not found:
        raise InputError(f"no product of the knowledge base matches {text!r}; products: {_listing(catalogue)}")
    raise InputError(f"{text!r} could mean {len(found)} products: {_listing(found)}; name one by its ID")


def _listing(products: Sequence[dict[str, Any]], most: int = 12) -> str:
    names = [f"{p['id']} ({p['kind']})" if p.get("kind") else p["id"] for p in products]
    return ", ".join(names[:most]) + (f" and {len(names) - most} more" if len(names) > most else "")


def _near(token: str, catalogue: Sequence[dict[str, Any]]) -> str:
    import difflib

    close = difflib.get_close_matches(token.lower(), [p["id"].lower() for p in catalogue], n=5, cutoff=0.5)
    ids = [p["id"] for p in catalogue if p["id"].lower() in close]
    return f" (did you mean {', '.join(ids)}?)" if ids else f"; products: {_listing(catalogue)}"


def parse(text: str, catalogue: Sequence[dict[str, Any]], *, stations: Optional[int] = None,
          cycle_time: Optional[float] = None, quantity: Optional[int] = None) -> Instruction:
    """Read an instruction; options given on the command line win over the words."""
    if not text or not text.strip():
        raise InputError("the instruction is empty; say what to assemble, e.g. \"assemble one valve\"", "INSTRUCTION")
    if len(text) > 2000:
        raise InputError(f"the instruction is {len(text)} characters long; say what to assemble in a sentence", "INSTRUCTION")
    rest = text
    words_stations = words_ct = None
    m = _STATIONS.search(rest)
    if m:
        words_stations = _number(m.group(1) or m.group(2))
        rest = rest[:m.start()] + " " + rest[m.end():]
    m = _CYCLE.search(rest)
    if m:
        value = float(m.group(1) or m.group(3))
        unit = (m.group(2) or m.group(4) or "s").lower()
        words_ct = value * 60 if unit.startswith("min") else value
        rest = rest[:m.start()] + " " + rest[m.end():]
    try:
        product, matched = resolve_product(rest, catalogue)
    except InputError as exc:
        raise InputError(exc.message, exc.where or "INSTRUCTION") from None
    # Quantities: the first number left once the product ID, stations and cycle time are gone.
    rest_q = re.sub(rf"\b{re.escape(product)}\b", " ", rest, flags=re.I)
    rest_q = re.sub(r"\ban?\s+(dozen|hundred)\b", r"\1", rest_q, flags=re.I)
    loose = _LOOSE_TIME.search(rest_q)
    if loose:
        raise InputError(f"{loose.group(0).strip()!r} is a time, but the instruction does not say of what; write "
                         "\"cycle time 100 s\" (or pass --cycle-time) for the time per station", "INSTRUCTION")
    words_qty = None
    m = _QUANTITY.search(rest_q)
    if m:
        words_qty = _number(m.group(1))
        stray = re.search(r"\b\d+(?:\.\d+)?\b", rest_q[m.end():])
        if stray:
            raise InputError(f"the number {stray.group(0)} in the instruction is not a quantity, a station count or "
                             "a cycle time that the planner can read; say e.g. \"3 units of prv1 on 5 stations, "
                             "cycle time 250 s\"", "INSTRUCTION")
    inst = Instruction(text=text, product=product, matched=matched,
                       quantity=quantity if quantity is not None else (words_qty or 1),
                       stations=stations if stations is not None else words_stations,
                       cycle_time=cycle_time if cycle_time is not None else words_ct)
    if not 1 <= inst.quantity <= MAX_QUANTITY:
        raise InputError(f"the quantity must be 1 to {MAX_QUANTITY}, got {inst.quantity}", "--quantity" if quantity is not None else "INSTRUCTION")
    if inst.stations is not None and not 1 <= inst.stations <= 1000:
        raise InputError(f"the number of stations must be 1 to 1000, got {inst.stations}", "--stations" if stations is not None else "INSTRUCTION")
    if inst.cycle_time is not None and not (inst.cycle_time > 0 and inst.cycle_time < 1e9):
        raise InputError(f"the cycle time must be a positive number of seconds, got {inst.cycle_time:g}",
                         "--cycle-time" if cycle_time is not None else "INSTRUCTION")
    return inst
