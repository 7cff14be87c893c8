"""Pieces shared by the readers: decoding, cells, quantities, times, part lists (product names: naming.py)."""

from __future__ import annotations

import re
from typing import Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import ROLES, PartUsage

# A part number: a token with a digit that is not just a quantity ("p44", "A-1234", "DP4SC0504").
PART_NUMBER = re.compile(r"^(?=[^\s]*\d)(?=[^\s]*[A-Za-z])[A-Za-z0-9][\w./-]*$")

# A labelled note line ('Note: wear gloves', 'Revision: C', 'Author: ...'): kept as a note, never a step.
NOTE_LABEL = re.compile(
    r"^(?:notes?|nb|n\.b|caution|warning|attention|important|hint|remarks?|comments?|safety|ppe|info(?:rmation)?|"
    r"revision|rev|version|ver|author|written by|prepared by|checked by|approved(?: by)?|released(?: by)?|date|issued?|"
    r"drawing(?: no)?|dwg(?: no)?|doc(?:ument)?(?: no)?|page|line|station|cell|department|dept|plant|valid from|"
    r"scope|applies to|reference|ref|standard|product family|family|series|customer|order(?: no)?)\s*\.?\s*[:\-\u2013]\s*\S",
    re.IGNORECASE,
)

ROLE_WORDS = {
    "base": "base",
    "reference": "base",
    "ref": "base",
    "base part": "base",
    "reference part": "base",
    "assembly": "assembly",
    "assembly part": "assembly",
    "tooling": "tooling",
    "fixture": "tooling",
    "product": "product",
}


def decode(data: bytes, source: str) -> str:
    """UTF-8 text (a BOM is dropped); binary or undecodable bytes are an InputError with the line."""
    if b"\x00" in data[:8192]:
        line = data[: data.index(b"\x00")].count(b"\n") + 1
        raise InputError("binary file (NUL byte); expected a text document", f"{source}:{line}")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise InputError(f"not UTF-8 text (byte 0x{data[exc.start]:02x} at offset {exc.start})", f"{source}:{line}") from None
    return text


def parse_time(text: str, where: str) -> Optional[float]:
    """'31', '31 s', '31s', '1.5 min', '2:05' (m:ss) -> seconds; '' -> None."""
    t = text.strip().rstrip(".").strip().lower()
    if not t or t in ("-", "—", "n/a", "na"):
        return None
    m = re.fullmatch(r"(\d+):(\d{1,2})", t)
    if m:
        return float(int(m.group(1)) * 60 + int(m.group(2)))
    m = re.fullmatch(r"(\d+(?:[.,]\d+)?)\s*(s|sec|secs|seconds?|min|mins|minutes?|m|h|hours?)?", t)
    if not m:
        raise InputError(f"cannot read the time {text.strip()!r} (expected seconds, e.g. '31 s')", where)
    value = float(m.group(1).replace(",", "."))
    unit = m.group(2) or "s"
    if unit.startswith("m"):
        value *= 60
    elif unit.startswith("h"):
        value *= 3600
    return value


def split_list(cell: str) -> list[str]:
    """A list cell: ';' separates items; without ';', ',' does. Empty items are dropped."""
    sep = ";" if ";" in cell else ","
    return [item.strip() for item in cell.split(sep) if item.strip()]


# "subassembly from Process 4", "valve core subassembly from step 4", "the previous step assembly": the work
# piece an earlier step made (model.PartUsage.previous_assembly), not a part to take from stock.
PREVIOUS_ASSEMBLY = re.compile(
    r"^(?:the\s+)?(?:(?:(?!and\b|or\b)[^\W\d_][\w-]*\s+){0,3}?(?:sub-?assembly|assembly|sub-?assemblies|assemblies|work\s*piece)"
    r"\s+(?:from|of)\s+(?:the\s+)?(?:(?:process|step|operation|op)\.?\s*(?P<n>\d+)|previous\s+(?:step|process|operation))"
    r"|previous(?:\s+step)?\s+(?:sub-?)?assembl(?:y|ies))$",
    re.IGNORECASE,
)


def split_parts(cell: str) -> list[str]:
    """The items of a part list: split_list, and an item joined to the next by "and".

    "1 conical spring p143 and subassembly from Process 5" is two items: "and" parts two items
    where the one before it ends in a part number or the one after it opens with a quantity or
    is an earlier step's work piece ("1 spring seat and subassembly from Process 4"). Elsewhere
    "and" belongs to a name ("nut and washer set p12").
    """
    out: list[str] = []
    for item in split_list(cell):
        pieces = re.split(r"\s+and\s+", item)
        current = pieces[0]
        for piece in pieces[1:]:
            before = current.split()
            ends_in_number = len(before) >= 2 and bool(PART_NUMBER.match(before[-1].rstrip(".,")))
            after = piece.strip().rstrip(".")
            if after and (ends_in_number or re.match(r"^\d+(?:\.\d+)?\s*(?:x|×|pcs\.?|pc\.?)?\s+\S", after, re.IGNORECASE)
                          or PREVIOUS_ASSEMBLY.match(after)):
                out.append(current.strip())
                current = piece
            else:
                current = f"{current} and {piece}"
        out.append(current.strip())
    return [item for item in out if item]


def parse_refs(cell: str, where: str) -> list[str]:
    """Predecessor references: '2, 3', '2 and 3', 'op 10; op 20', 'none' -> ['2', '3']."""
    cell = cell.strip().rstrip(".")
    if not cell or cell.lower() in ("-", "—", "none", "n/a", "start"):
        return []
    items = re.split(r"\s*(?:[,;/&+]|\band\b)\s*", cell)
    refs = []
    for item in items:
        item = item.strip()
        if not item:
            continue
        m = re.fullmatch(r"(?:(?:op(?:eration)?|step|no\.?|#)\s*)?(\w[\w.-]*)", item, re.IGNORECASE)
        if not m:
            raise InputError(f"cannot read the predecessor {item!r} (expected step numbers such as '2, 3')", where)
        refs.append(m.group(1))
    return refs


def normalize_op_code(text: str) -> Optional[str]:
    """'60', 'OP60', 'op 60', 'Op. 060' -> 'op 60'; other codes are kept as written."""
    t = text.strip()
    if not t:
        return None
    m = re.fullmatch(r"(?:op(?:eration)?\.?\s*)?0*(\d+)", t, re.IGNORECASE)
    return f"op {m.group(1)}" if m else t


def numbers_are_codes(numbers: list[str]) -> bool:
    """Whether a document's step numbers are operation codes: 10, 20, 30 (or 010, 5, 10, 15), not 1, 2, 3.

    Plants number operations in tens so that one can be put in between later; such numbers are
    codes, and the steps are numbered by position. Numbers that are not all given, not whole or
    repeat are no codes (the caller's own checks report them).
    """
    raw = [n.strip().rstrip(".") for n in numbers]
    if not raw or not all(n.isdigit() for n in raw):
        return False
    values = [int(n) for n in raw]
    if len(set(values)) != len(values) or 0 in values:
        return False
    if values == list(range(1, len(values) + 1)):
        return False
    if any(len(n) > 1 and n.startswith("0") for n in raw):
        return True  # "010", "0020"
    return all(v % 10 == 0 for v in values) or (len(values) >= 2 and all(v % 5 == 0 for v in values))


NUMBER_WORDS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
    "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fourteen": 14, "sixteen": 16, "twenty": 20,
}
# A unit after a number makes it a measure that belongs to the part's name ("100 mm cutting blade", "24 V motor").
_UNITS = {
    "mm", "cm", "dm", "m", "km", "um", "µm", "μm", "in", "inch", "inches", "ft", "mil",
    "v", "mv", "kv", "vac", "vdc", "a", "ma", "w", "kw", "n", "nm", "n·m", "n-m", "kn", "kg", "g", "mg",
    "bar", "mbar", "psi", "pa", "kpa", "mpa", "hz", "khz", "l", "ml", "ohm", "ohms", "kohm", "Ω", "°", "°c",
    "deg", "awg", "mm²", "mm2", "ah", "mah",
}
_SIZE_SIGNS = {"x", "×", "*"}
# A word before a number that makes it a measure: "dia 2.5", "size 4".
_MEASURE_WORDS = {"dia", "dia.", "diameter", "ø", "size", "length", "width", "thickness"}
_NUMBER = re.compile(r"^\d+(?:\.\d+)?$")
_TIMES = re.compile(r"^(\d+)[x×]$", re.IGNORECASE)  # "2x spring p91"
_COUNT_WORDS = {"x", "×", "pcs", "pcs.", "pc", "pc.", "off"}


def number_value(token: str) -> Optional[float]:
    """The value of a number token ('4', '0.5', 'two', '2x'), or None."""
    low = token.strip("\"'").lower()
    if _NUMBER.match(low):
        return float(low)
    m = _TIMES.match(low)
    if m:
        return float(m.group(1))
    return float(NUMBER_WORDS[low]) if low in NUMBER_WORDS else None


def is_count(words: list[str], k: int) -> bool:
    """Whether words[k], a number, counts the parts the phrase names, or belongs to their name.

    A number that a unit follows is a measure ("100 mm cutting blade", "24 V motor"), and a number in
    a size is part of it ("M4 x 12", "4 x 12", "dia 2.5"): both belong to the name. A count is a
    leading number before the rest of the name ("4 M4 x 12 Torx screws": 4 of "M4 x 12 Torx screws").
    """
    token = words[k].strip("\"'")
    if number_value(token) is None:
        return False
    if _TIMES.match(token):
        return True  # "2x": a count as written
    nxt = words[k + 1].strip("\"'.,;:") if k + 1 < len(words) else ""
    if nxt.lower() in _UNITS and nxt != "a":  # a lower-case "a" is the article
        return False
    if nxt.lower() in _SIZE_SIGNS and k + 2 < len(words) and words[k + 2][:1].isdigit():
        return False  # "4 x 12"
    if k >= 1 and words[k - 1].lower() in _MEASURE_WORDS:
        return False  # "dia 2.5"
    if k >= 2 and words[k - 1].lower() in _SIZE_SIGNS and re.search(r"\d", words[k - 2]):
        return False  # the 12 of "M4 x 12"
    return True


def shortened(text: str, width: int = 80) -> str:
    """A line as a message quotes it: whole up to `width` characters, else cut with "..."."""
    return text if len(text) <= width else text[:width - 3] + "..."


def split_count(text: str) -> tuple[Optional[float], str]:
    """A leading count and the rest of the name: '4 M4 x 12 Torx screws' -> (4, 'M4 x 12 Torx screws').

    '2x spring', '2 x spring', '3 pcs washer' are counts too; '100 mm cutting blade', '24 V motor'
    and '4 x 12 screws' have none (the number belongs to the name). The one rule of all readers.
    """
    words = text.split()
    if len(words) < 2 or not is_count(words, 0):
        return None, text
    rest = words[1:]
    if len(rest) > 1 and rest[0].lower() in _COUNT_WORDS and not _TIMES.match(words[0]):
        rest = rest[1:]
    return number_value(words[0]), " ".join(rest)


_NAME_WORD = re.compile(r"^[^\W\d_]+(?:-[^\W\d_]+)*$")


def _role_stripped(item: str) -> str:
    text = item.strip().rstrip(".")
    m = re.search(r"\(([^()]*)\)\s*$", text)
    if m and m.group(1).strip().lower() in ROLE_WORDS:
        text = text[: m.start()].strip()
    return text


def one_before_unit(item: str) -> bool:
    """Whether a part item reads '1 <unit> <words> <part ID>' ('1 bar clamp block p6074', '1 mm spacer p12').

    Alone, the 1 is read as a measure ('1 mm spacer': the name); in a part list that writes a count before
    every other part it is the count (`counts_before_units`).
    """
    words = _role_stripped(item).split()
    return (len(words) >= 4 and words[0] == "1" and words[1].lower() in _UNITS and words[1] != "a"
            and all(_NAME_WORD.match(w) for w in words[2:-1]) and bool(PART_NUMBER.match(words[-1])))


def counts_before_units(items: list[str]) -> bool:
    """Whether a product's part items write a count before every part, so that '1 bar clamp block p6074' is
    one 'bar clamp block' and not a 1 bar one (issue 12 §2).

    Conservative: only a leading 1 (a 1 read as a count where it was a measure still gives the right number
    of parts), only in a part list with at least one other part, and only when every other part has a count
    ('1 clamp screw p6075'); a list that writes a part without a count ('O-ring p201') keeps '1 mm spacer'
    as a name. A Qty column gives the counts itself (the callers do not ask then).
    """
    others = [i for i in items if not one_before_unit(i) and not PREVIOUS_ASSEMBLY.match(split_count(_role_stripped(i))[1])]
    return len(others) < len(items) and bool(others) and all(split_count(_role_stripped(i))[0] is not None for i in others)


def parse_part(item: str, counted: bool = False) -> PartUsage:
    """'1 O-ring p175', '2x spring p91', 'valve housing p109 (base)', 'O-ring p167' -> PartUsage.

    "1 subassembly from Process 2" is an earlier step's work piece (previous_assembly), no part.
    `counted`: the part list writes a count before every part (counts_before_units), so the 1 of
    '1 bar clamp block p6074' is the count, not a measure.
    """
    text = item.strip().rstrip(".")
    role = None
    m = re.search(r"\(([^()]*)\)\s*$", text)
    if m and m.group(1).strip().lower() in ROLE_WORDS:
        role = ROLE_WORDS[m.group(1).strip().lower()]
        text = text[: m.start()].strip()
    if counted and one_before_unit(text):
        quantity, text = 1.0, text.split(None, 1)[1]
    else:
        quantity, text = split_count(text)
    if PREVIOUS_ASSEMBLY.match(text):
        # "subassembly from Process 4": the work piece of an earlier step, named as the document names it.
        return PartUsage(name=text, quantity=quantity, role=role, previous_assembly=True)
    tokens = text.split()
    number = None
    if len(tokens) >= 2 and PART_NUMBER.match(tokens[-1]):
        number = tokens[-1]
        tokens = tokens[:-1]
    elif len(tokens) == 1 and PART_NUMBER.match(tokens[0]) and re.fullmatch(r"[A-Za-z]{1,3}\d+", tokens[0]):
        number = tokens[0]
    name = " ".join(tokens) if tokens else (number or "")
    assert role is None or role in ROLES
    return PartUsage(name=name, part_number=number, quantity=quantity, role=role)
