"""The question grammar's word tables, kept as data (grammar.json), and the matchers built from them.

A question is read as an intent with slots (parse.py): the product, a step (by number,
ordinal, first/last, operation code or the operation's own words), a direction (before /
after, directly or transitively), what is asked about (steps, tools, parts, time) and the
feature of a yes/no or list question. The phrases that fill the slots and signal the
intents are the tables below; a new phrasing is a new table entry, not a new code path.
"""

from __future__ import annotations

import json
import re
from functools import lru_cache
from pathlib import Path
from typing import Optional

_FILE = Path(__file__).with_name("grammar.json")


@lru_cache(maxsize=1)
def tables() -> dict:
    with open(_FILE, encoding="utf-8") as fh:
        return json.load(fh)


def alternation(phrases: list[str]) -> str:
    """The phrases as one regex alternation, longest first (plain words as whole words, 're:' entries as written)."""
    out = []
    for p in sorted(phrases, key=len, reverse=True):
        if p.startswith("re:"):
            out.append(f"(?:{p[3:]})")
        else:
            out.append(r"\b" + r"\s+".join(re.escape(w) for w in p.split()) + r"\b")
    return "|".join(out)


@lru_cache(maxsize=None)
def pattern(section: str, name: str) -> "re.Pattern[str]":
    """The compiled alternation of one table, e.g. pattern('slots', 'first')."""
    phrases = tables()[section][name]
    if isinstance(phrases, dict):
        phrases = phrases["words"]
    return re.compile(alternation(phrases), re.IGNORECASE)


@lru_cache(maxsize=None)
def cue(name: str, section: str = "cues") -> "re.Pattern[str]":
    """A cue table compiled in its own order (its entries are alternatives by priority)."""
    entries = tables()[section][name]
    return re.compile("|".join(f"(?:{e[3:]})" if e.startswith("re:") else r"\b" + re.escape(e) + r"\b" for e in entries))


def roles() -> list[tuple["re.Pattern[str]", str]]:
    """(pattern, role) in the order the roles are tried."""
    return [(cue(role, "roles"), role) for role in tables()["roles"] if not role.startswith("_")]


def has(section: str, name: str, text: str) -> bool:
    return pattern(section, name).search(text) is not None


def words(section: str, name: str) -> str:
    """The table as a regex fragment (an alternation) to embed in a larger pattern."""
    return alternation(tables()[section][name])


@lru_cache(maxsize=1)
def joining_verbs() -> frozenset[str]:
    """Plain joining verbs (the first verb_synonyms group: fit, mount, install, put, ...): any step's verb."""
    return frozenset(tables()["verb_synonyms"]["groups"][0])


@lru_cache(maxsize=1)
def generic() -> frozenset[str]:
    return frozenset(tables()["generic"])


@lru_cache(maxsize=1)
def _unsupported() -> tuple["re.Pattern[str]", "re.Pattern[str]"]:
    t = tables()["unsupported"]
    return re.compile(alternation(t["words"]), re.IGNORECASE), re.compile(alternation(t["asks"]), re.IGNORECASE)


_WH_OBJECT = re.compile(
    r"^(?:(?:and|so|then|ok|okay)\s+)?(?:what|which)\s+(?:is|are|was|were|'s)?\s*(?:the\s+|a\s+|an\s+)?((?:[\w-]+\s+){0,2}[\w-]+)"
)


def unsupported(low: str) -> Optional[str]:
    """What the question asks for that no process document states (a person, a price, a physical value), or None.

    Only what the question asks for counts (its wh-object: "what torque ...", "what is the rated
    power ..."), not words elsewhere ("Does prv1 require applying torque?" is a fine question).
    """
    words_re, asks_re = _unsupported()
    m = asks_re.search(low)
    if m:
        return m.group(0).strip()
    m = _WH_OBJECT.match(low)
    if m:
        w = words_re.search(m.group(1))
        if w:
            return w.group(0)
    m = re.match(r"^(?:what|which)\s+(?:is|are)\s+(?:the\s+)?([\w-]+(?:\s+[\w-]+)?)\s+(?:of|for|in|on)\b", low)
    if m:
        w = words_re.search(m.group(1))
        if w:
            return w.group(0)
    # a bare noun phrase asked ("brake block material for tbu3?"): its head noun, before "for/of/on"
    # ("material spec of the hinge bolt on lhj5": the noun before the word that only says it is a value)
    m = re.match(r"^(?:[a-z]+-?\d+[a-z0-9-]*\s*[:,-]?\s+)?(?:the\s+)?((?:[\w-]+\s+){0,3}?[\w-]+?)(?:\s+(?:spec|specs|specification|grade|rating|requirement))?"
                 r"(?:\s+(?:for|of|on|in)\s+(?:the\s+)?[\w-]+(?:\s+[\w-]+){0,3}?)?\s*$", low)  # "scm6 target cycle time"
    if m and not re.match(r"(?:what|which|how|who|where|when|why|is|are|does|do|can|list|give|show|name|tell)\b", m.group(1)):
        w = next((w for w in words_re.finditer(m.group(1)) if w.end() == len(m.group(1))), None)
        if w:
            return w.group(0)
    return None


@lru_cache(maxsize=1)
def _rewrites() -> tuple[tuple["re.Pattern[str]", str], ...]:
    return tuple((re.compile(p), r) for p, r in tables()["rewrites"])


def rewrite(low: str) -> str:
    """The lower-cased question in the grammar's own words: contractions spelled out, abbreviations
    ("op", "ops", "secs") expanded, a polite preamble ("could you tell me ...") dropped."""
    for pat, rep in _rewrites():
        low = pat.sub(rep, low)
    return re.sub(r"\s+", " ", low).strip()
