"""What `kb query` checks in a user's SPARQL before a store sees it.

A light scanner (strings, IRIs, comments and variables skipped; SPARQL 1.1 §19 terminals,
simplified) finds three things the engines report badly or do silently: an update where a
query belongs, a SERVICE clause (the embedded store would fetch that address), and a prefix
that is used but not declared. Positions are line:column in the user's own text.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from assemplanner.errors import InputError

UPDATE_WORDS = {"INSERT", "DELETE", "LOAD", "CLEAR", "DROP", "CREATE", "ADD", "MOVE", "COPY", "WITH"}

_TOKEN = re.compile(
    r"""
      (?P<ws>\s+)
    | (?P<comment>\#[^\n]*)
    | (?P<string>'''(?:[^'\\]|\\.|'(?!''))*'''|\"\"\"(?:[^"\\]|\\.|"(?!""))*\"\"\"|'(?:[^'\\\n]|\\.)*'|"(?:[^"\\\n]|\\.)*")
    | (?P<iri><[^<>"{}|^`\\\s]*>)
    | (?P<bnode>_:[\w.\-]+)
    | (?P<var>[?$][A-Za-z0-9_\u00B7\u00C0-\uFFFF]+)
    | (?P<pname>[A-Za-z\u00C0-\uFFFF][\w.\-\u00B7\u00C0-\uFFFF]*?:|:)(?P<local>[\w\-.:%\\\u00B7\u00C0-\uFFFF]*)
    | (?P<word>[A-Za-z_][A-Za-z0-9_]*)
    | (?P<other>.)
    """,
    re.VERBOSE | re.DOTALL,
)


@dataclass(frozen=True)
class Token:
    kind: str
    text: str
    offset: int


def tokens(text: str) -> list[Token]:
    out = []
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind in ("ws", "comment"):
            continue
        if kind == "local":  # a prefixed name: the pname group matched too
            kind = "pname"
        out.append(Token(kind, m.group(0), m.start()))
    return out


def position(text: str, offset: int) -> str:
    line = text.count("\n", 0, offset) + 1
    col = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return f"{line}:{col}"


def _prologue_end(toks: list[Token]) -> int:
    """Index of the first token after PREFIX/BASE declarations."""
    i = 0
    while i < len(toks):
        word = toks[i].text.upper() if toks[i].kind == "word" else ""
        if word == "PREFIX":
            i += 3
        elif word == "BASE":
            i += 2
        else:
            break
    return i


def refuse_update(text: str) -> None:
    toks = tokens(text)
    i = _prologue_end(toks)
    if i < len(toks) and toks[i].kind == "word" and toks[i].text.upper() in UPDATE_WORDS:
        raise InputError(
            f"updates are not allowed here ({toks[i].text.upper()} at {position(text, toks[i].offset)}); "
            "use kb ingest or kb remove to change the knowledge base",
            "kb query",
        )


def service_clause(text: str) -> Token | None:
    """The first SERVICE keyword of a query (not inside a string, IRI or comment), or None."""
    return next((t for t in tokens(text) if t.kind == "word" and t.text.upper() == "SERVICE"), None)


def refuse_service(text: str) -> None:
    t = service_clause(text)
    if t is not None:
        raise InputError(
            f"SERVICE at {position(text, t.offset)} would send a request to another server; "
            "the embedded store does not reach the network unless you pass --allow-service",
            "kb query",
        )


def undeclared_prefix(text: str, known: dict[str, str]) -> str | None:
    """A message naming the first prefix used but declared neither in the text nor in `known`."""
    toks = tokens(text)
    declared = set(known)
    for k, t in enumerate(toks):
        if t.kind == "word" and t.text.upper() == "PREFIX" and k + 1 < len(toks) and toks[k + 1].kind == "pname":
            declared.add(toks[k + 1].text.split(":", 1)[0])
    for k, t in enumerate(toks):
        if t.kind != "pname":
            continue
        if k > 0 and toks[k - 1].kind == "word" and toks[k - 1].text.upper() == "PREFIX":
            continue
        prefix = t.text.split(":", 1)[0]
        if prefix not in declared:
            have = ", ".join(f"{p}:" for p in sorted(declared)) or "none"
            return (f"prefix {prefix}: at {position(text, t.offset)} is not declared "
                    f"(declared here: {have}; add PREFIX {prefix}: <...>)")
    return None
