"""Normalized operation types, from operation names.

Planning and skill mapping key on the type, not on the free-text name, so "Install O-ring",
"Fit rubber ring" and "O-ring fitting" all become `oring_fitting`. The table is data
(operation_types.json beside this module, documented there); a knowledge-base folder can
extend it with its own operation_types.json, whose entries are tried first.

A step is classified by what its operation name says, in this order:

1. the name's last word, when it names the work ("Leak test", "Laser marking");
2. the name's leading verb ("Clamp valve body", "Press bushing"), unless it only says that a
   part goes in ("Install", "Fit", "Mount", ...: the generic type), or the part it names says
   the work better ("Press in O-rings");
3. after a generic verb, the part the name names, by its head word ("Install lock nut", but not
   "Fit grease nipple"); a name without a verb first, by a pattern anywhere ("High-pressure air blow");
4. for a name that only says a part goes in: the joining method its description states, by the
   leading verb of one of its clauses or a phrase ("... and drive in the two screws",
   "... until it clicks", "... in the body fixture"), else the generic type;
5. for a name that says nothing about the work: its description's first clause whose verb names
   work, else a pattern of a kind of work anywhere in it; else "other".

A word deep in a description never overrides a name that names the work: "Clamp valve body:
... then blow out the chips" is fixturing, not an air blow.
"""

from __future__ import annotations

import contextlib
import contextvars
import json
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Optional

from assemplanner.errors import InputError

_TABLE = Path(__file__).with_name("operation_types.json")
TABLE_NAME = _TABLE.name

# The knowledge base being ingested may bring its own table; readers call classify() without
# knowing which knowledge base they read for, so ingest sets it here for the duration.
_extra_table: contextvars.ContextVar[Optional[str]] = contextvars.ContextVar("extra_table", default=None)


@dataclass(frozen=True)
class OpType:
    type: str
    label: str
    patterns: tuple[re.Pattern[str], ...]
    verbs: Optional[re.Pattern[str]] = None  # the whole leading word
    nouns: frozenset[str] = frozenset()
    phrases: tuple[re.Pattern[str], ...] = ()
    method: bool = False
    generic: bool = False
    wins_over: frozenset[str] = frozenset()
    user: bool = False  # from a knowledge-base folder's own table


@contextlib.contextmanager
def using_table(path: Optional[Path]):
    """Classify with the table at `path` (tried first) inside the block, if the file exists."""
    token = _extra_table.set(str(path) if path is not None and Path(path).is_file() else None)
    try:
        yield
    finally:
        _extra_table.reset(token)


def _entry(item: dict, user: bool) -> OpType:
    verbs = item.get("verbs") or []
    return OpType(
        type=item["type"], label=item.get("label", item["type"]),
        patterns=tuple(re.compile(p, re.IGNORECASE) for p in item["patterns"]),
        # inflected forms too: "clamps", "pressed", "soldering", "glued"
        verbs=re.compile(rf"(?:{'|'.join(verbs)})(?:s|es|ed|d|ing)?", re.IGNORECASE) if verbs else None,
        nouns=frozenset(n.lower() for n in item.get("nouns") or []),
        phrases=tuple(re.compile(p, re.IGNORECASE) for p in item.get("phrases") or []),
        method=bool(item.get("method")), generic=bool(item.get("generic")),
        wins_over=frozenset(item.get("wins_over") or []), user=user,
    )


@lru_cache(maxsize=8)
def load_entries(extra: Optional[str] = None) -> tuple[OpType, ...]:
    """The table's entries in match order; `extra` is the path of a user table tried first."""
    entries = []
    paths = ([(Path(extra), True)] if extra else []) + [(_TABLE, False)]
    for path, user in paths:
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            entries += [_entry(item, user) for item in data["types"]]
        except (OSError, ValueError, KeyError, TypeError, AttributeError, re.error) as exc:
            raise InputError(f"cannot read the operation-type table: {exc}", str(path)) from None
    return tuple(entries)


_WORD = re.compile(r"[a-z]+(?:-[a-z]+)*")
# "Pre-tighten", "post-snap check", "re-check": the prefix says when, the verb says what.
_PREFIX = re.compile(r"^(?:pre|post|re)-")
_CLAUSE_END = re.compile(r"[,;:.]\s*(?:and\s+|then\s+)?|\s+(?:and|then)\s+", re.IGNORECASE)


def _clauses(text: str):
    """(where, clause) of a description: "Put the cover on, | then drive in the screws; | check it."."""
    at = 0
    for m in _CLAUSE_END.finditer(text):
        yield at, text[at:m.start()]
        at = m.end()
    yield at, text[at:]


def _leading(text: str, table: tuple[OpType, ...]) -> Optional[OpType]:
    """The entry whose verb is the text's first word ("Clamp the body" -> fixturing)."""
    m = _WORD.match(text.strip().lower())
    if not m:
        return None
    word = _PREFIX.sub("", m.group())
    for candidate in (word, word.split("-")[0]):  # "twist-lock": twist
        for e in table:
            if e.verbs is not None and e.verbs.fullmatch(candidate):
                return e
    return None


# Words after which a name goes on to say where or with what: "Install O-ring on the stem".
_PREPOSITIONS = {"on", "onto", "in", "into", "to", "over", "with", "at", "for", "from", "through", "under", "behind",
                 "between", "inside", "against", "around", "across", "along", "below", "above", "by", "using"}


def _heads(name: str) -> list[tuple[int, int]]:
    """Spans of the head words of the parts a name names after its verb: "Fit grease nipple" names
    a nipple, "Install O-ring and spring on the stem" an O-ring and a spring."""
    words = list(_WORD.finditer(name.lower()))[1:]
    heads, last = [], None
    for w in words:
        if w.group() in _PREPOSITIONS:
            if last is None:
                continue  # a particle of the verb: "Press in O-rings"
            break
        if w.group() == "and":
            heads.append(last)
            last = None
            continue
        last = w
    heads.append(last)
    return [(w.start(), w.end()) for w in heads if w is not None]


def _names_part(e: OpType, name: str, heads: list[tuple[int, int]]) -> bool:
    """Whether a pattern of `e` matches a head word of the name (not a word that qualifies it)."""
    return any(m.start() < end and m.end() > start for p in e.patterns for m in p.finditer(name) for start, end in heads)


def _by_name(name: str, table: tuple[OpType, ...]) -> tuple[Optional[OpType], bool]:
    """(the entry the name names, whether the name only says that a part goes in)."""
    words = _WORD.findall(name.lower())
    if len(words) > 1:
        last = next((e for e in table if words[-1] in e.nouns), None)
        if last is not None:
            return last, False
    # A lone word may be a noun as well as a verb ("wire", "plug", "drive"): only a word that
    # leads a longer name is read as its verb; a lone word goes by the patterns alone.
    verb = _leading(name, table) if len(words) > 1 else None
    if verb is None:
        # no verb first ("High-pressure air blow", "Carrier tape break-off"): any pattern says it
        matched = next((e for e in table if any(p.search(name) for p in e.patterns)), None)
        return matched, matched is not None and matched.generic
    heads = _heads(name)
    # After a verb, the part it names may say the work better than the verb ("Install lock nut",
    # "Press in O-rings"); a word that only qualifies the part does not ("Fit grease nipple").
    part = next((e for e in table if not e.generic and _names_part(e, name, heads)), None)
    if verb.generic:
        return (part, False) if part is not None else (verb, True)
    return (part if part is not None and verb.type in part.wins_over else verb), False


def _method(description: str, table: tuple[OpType, ...]) -> Optional[OpType]:
    """The joining method a description states first: a phrase, or a clause's leading verb."""
    found: list[tuple[int, int, int]] = []  # (where, phrases before verbs, table order)
    for at, clause in _clauses(description):
        e = _leading(clause, table)
        if e is not None and e.method:
            found.append((at, 1, table.index(e)))
    for order, e in enumerate(table):
        for p in e.phrases:
            m = p.search(description)
            if m:
                found.append((m.start(), 0, order))
    return table[min(found)[2]] if found else None


def _by_description(description: str, table: tuple[OpType, ...]) -> Optional[OpType]:
    """For a name that says nothing: the first clause's verb that names work, else a pattern of a
    kind of work anywhere ("Balance rotor: ... on the balancing machine"), but not the generic
    type's ("deburr both mounting holes" mounts nothing)."""
    for _at, clause in _clauses(description):
        e = _leading(clause, table)
        if e is not None:
            return (_method(description, table) or e) if e.generic else e
    return next((e for e in table if not e.generic and any(p.search(description) for p in e.patterns)), None)


def classify(operation: str, description: str = "", extra: Optional[str] = None) -> str:
    table = load_entries(extra or _extra_table.get())
    # A knowledge base's own entries are tried first, by their patterns, as they always were.
    for e in table:
        if e.user and any(p.search(operation) for p in e.patterns):
            return e.type
    own = tuple(e for e in table if not e.user)
    entry, generic = _by_name(operation, own)
    if entry is not None:
        method = _method(description, own) if generic else None
        return (method or entry).type
    # The name says nothing about the work ("Prepare housing"): the description does.
    for e in table:
        if e.user and any(p.search(description) for p in e.patterns):
            return e.type
    found = _by_description(description, own)
    return found.type if found is not None else "other"


def label(op_type: str) -> str:
    for e in load_entries():
        if e.type == op_type:
            return e.label
    return op_type.replace("_", " ")


def types() -> list[str]:
    return [e.type for e in load_entries()] + ["other"]
