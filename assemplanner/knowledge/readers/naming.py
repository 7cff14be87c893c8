"""Product naming: which product a heading, a title line, a product cell, a sheet or a file names.

Issue 12 §1. Plants title work instructions in many ways ("# Work instruction: hydraulic
cylinder HC2", "## HC2 — double-acting hydraulic cylinder", "# Ball valve bv40 (rev. C)",
"Product: HC2", a title line over a "Product family: hydraulic cylinders" line), so a product
is recognised by what a line contains, not by a fixed opening phrase: an ID token (letters and
digits in one token: HC2, bv40, PRV-1, cm16; digits alone only after a label or "Assembly
process for"), with or without a kind and decoration (revisions, dates, parentheses, markup).

Every place that names a product (a heading, a product column, a sheet, a file name) splits
kind and ID with the same `split_name`, and IDs compare case-insensitively (`product_key`), so
"bv40", "BV40" and "ball valve bv40" are one product. Where a line holds two ID-shaped tokens, a
token that names no product (a rating IP65 or DN25, a size 6x50, a document number WI-114) and a
token written inside the kind ("Room CO2 sensor CRS7": words lead from it to the ID that ends the
kind) give way to the other; a formula or a thread in the kind (CO2, H2O, M8) is no second reading,
any other choice (two products, "Seal kit SK4 for hydraulic cylinder HC2") is recorded as a note
that `kb validate` reports. A plain title line may carry a description after a dash ("Centrifuge
rotor CTR9 - swing-out rotor, 6 x 50 ml"): only the name counts towards its length.

A kind is what the name says before (or after) the ID, without its lead-in ("Assembly process for",
"Assembly steps for", "Work steps for", "Steps to assemble"), decoration and ratings ("24 V DC"), in
lower case but for a word written in capitals ("DC isolator switch", "LED curing light"); a kind
may end in "assembly" ("tiller tine assembly TTA2"), and "assembly" alone is no kind.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from pathlib import PurePath
from typing import Optional

# A token of letters, digits and inner . / + - (never ending in punctuation).
_TOKEN = re.compile(r"[^\W_](?:[\w./+-]*[^\W_])?")
_HAS_LETTER = re.compile(r"[^\W\d_]")
# Tokens with letters and digits that are measures, ordinals or counts, not product IDs.
_MEASURE = re.compile(
    r"^\d+(?:[.,]\d+)?(?:mm|cm|dm|m|km|um|µm|kg|g|mg|t|s|ms|min|h|hrs?|bar|mbar|pa|kpa|mpa|n|nm|kn|v|mv|kv|a|ma|w|kw|"
    r"hz|khz|l|ml|psi|rpm|x|pcs|pc|st|nd|rd|th|d|k|°c|c|f)$",
    re.IGNORECASE,
)
_REVISION_TOKEN = re.compile(r"^(?:rev|revision|ver)\.?\d[\w.]*$", re.IGNORECASE)
# A place or a part of a document written as one token ("line3", "station12", "step4"): no product ID.
_PLACE_TOKEN = re.compile(r"^(?:line|station|cell|step|page|sheet|table|fig|figure|section|chapter)\d+$", re.IGNORECASE)
# A document's own number ("WI-114", "SOP-0042", "DOC-7"): a product ID only when nothing else is one.
_DOC_NUMBER = re.compile(r"^(?:wi|sop|doc|qp|ai|aa|pi|ws|ps|frm|form|dwg|drw|ecn|eco)-\d[\w.-]*$", re.IGNORECASE)
# A size written as one token ("6x50", "10x20mm", "M8x20"): a product ID only when nothing else is one.
_DIMENSION = re.compile(r"^(?:m)?\d+(?:[.,]\d+)?(?:x\d+(?:[.,]\d+)?)+(?:mm|cm|m|ml|l|in)?$", re.IGNORECASE)
# A chemical formula or a metric thread inside a kind ("Room CO2 sensor", "H2O filter", "M8 hex bolt"): the
# product's ID is another token when there is one. Formulas of two elements are matched in any case ("co2"),
# one-element gases and threads only as written (O2, N2, M8), since 'n2' or 'm8' may well be a product's ID.
_FORMULA = re.compile(r"^(?:co2|h2o|h2o2|nh3|ch4|c3h8|c4h10|so2|no2|n2o|sf6|h2s)$", re.IGNORECASE)
_FORMULA_AS_WRITTEN = re.compile(r"^(?:O2|O3|N2|H2|M\d+(?:[.,]\d+)?)$")
# A word before a token that makes it something else than a product ID ("step 10", "ISO 9001", "page 2").
_NOT_BEFORE = {
    "step", "op", "operation", "page", "section", "chapter", "figure", "fig", "table", "appendix", "annex", "rev",
    "revision", "version", "ver", "issue", "edition", "drawing", "dwg", "iso", "din", "en", "station", "line",
    "cell", "workstation", "sheet", "doc", "document", "form", "no", "nr", "release",
}
# Words after which such a word still opens a reference ("see table 3", "work step 4a", "per drawing D12");
# after any other word it ends a kind instead ("Bedside table NST2", "Load cell LC5", "Docking station DS3").
_REFERENCE_LEAD = {
    "see", "cf", "per", "acc", "according", "refer", "in", "on", "at", "to", "of", "the", "a", "an", "and", "or",
    "for", "from", "with", "by", "as", "under", "into", "onto", "via", "vs", "this", "next", "previous", "each",
    "assembly", "work", "process", "production", "manufacturing", "routing", "procedure", "instruction",
    "instructions", "operation", "sub", "main", "final",
}
# Decoration around a name: "(rev. C)", "[draft]", "rev. C", "version 2.1", "2026-03-01", "page 1 of 3".
_DECORATION = [
    re.compile(r"\([^()]*\)|\[[^\[\]]*\]|\{[^{}]*\}"),
    # (a word of a name is no revision: 'Quick-release wheel axle'; a revision is a letter or two or holds a digit)
    re.compile(r"(?<![\w-])(?:rev(?:ision)?|ver(?:sion)?|issue|edition|release)\b\.?\s*[:#]?\s*"
               r"(?:[A-Za-z]{1,2}\b(?!-)|[\w.]*\d[\w.]*)", re.IGNORECASE),
    re.compile(r"\bpage\s+\d+(?:\s+of\s+\d+)?", re.IGNORECASE),
    re.compile(r"\b\d{4}-\d{1,2}-\d{1,2}\b|\b\d{1,2}[./]\d{1,2}[./]\d{2,4}\b"),
    re.compile(r"(?<![\w-])(?:draft|final|approved|released|obsolete|copy)\b(?!-)", re.IGNORECASE),
    re.compile(r"(?<![\w-])(?:variant|var\.|option|configuration|config|model\s+year)\s*[:#]?\s*\w[\w.]*", re.IGNORECASE),
]
# A rating after a kind ("safety relay, 24 V DC", "room thermostat – 230 V", "valve DN 15, PN 16, IP65"): no kind.
# A bare AC or DC before a word of the kind is the kind's own word ("DC isolator switch", "AC motor").
_RATING = re.compile(
    r"(?<![\w.])(?:\d+(?:[.,]\d+)?\s*(?:v|kv|mv|a|ma|va|w|kw|hz|khz|bar|mbar|psi|°c|nm|mm|l|ml)(?:\s*(?:ac|dc|ac/dc))?|"
    r"(?:ac|dc|ac/dc)(?!\s+[^\W\d_]{2,})|ip\s?\d{2}|dn\s?\d+|pn\s?\d+|\d+(?:[.,]\d+)?\s*(?:\"|in|inch))(?![\w/])",
    re.IGNORECASE,
)
_SEGMENTS = re.compile(r"\s+[-–—]+\s+|\s*[–—]+\s*|\s*\|\s*|:\s+|\s+/\s+")

PRODUCT_LABELS = {
    "product", "product id", "product no", "product number", "product name", "product code", "model", "model no",
    "model number", "article", "article no", "article number", "item no", "product assembly",
}
FAMILY_LABELS = {
    "product family", "family", "product type", "product group", "product line", "product kind", "kind", "type",
    "series", "category", "product category",
}
_DOC_WORDS = (
    r"assembly\s+process|assembly\s+sequence|assembly\s+instructions?|assembly\s+routing|work\s+instructions?|"
    r"process\s+sheet|routing\s+sheet|routing|operation\s+sheet|process\s+plan|work\s+plans?|bill\s+of\s+process|"
    r"manufacturing\s+instructions?|standard\s+work|(?:assembly|work|process|production|manufacturing)\s+"
    r"(?:steps|procedure)|instructions?|procedure|sop|title|document|subject|job"
)
_DOC_LABEL = re.compile(rf"^(?:{_DOC_WORDS})\b", re.IGNORECASE)
# A lead-in, decoration like the markup: "Assembly process for", "Work instruction for the", "Assembly steps for",
# "Work steps for", "Steps for", "Assembly of", "Assembling", "How to assemble the", "Steps to assemble".
_DOC_PREFIX = re.compile(
    rf"^(?:(?:the\s+)?(?:{_DOC_WORDS}|steps)\s+(?:for|of)\s+|assembly\s+of\s+|assembling\s+|"
    r"(?:(?:the\s+)?(?:how|steps|instructions|procedure)\s+)?to\s+assemble\s+)"
    r"(?:(?:the|a|an)\s+)?",
    re.IGNORECASE,
)
_LABEL = re.compile(r"^(?P<label>[^\W\d_][\w .#/&-]{0,40}?)\s*[:：]\s*(?P<value>\S.*)$")
# Words a kind does not end or start with: "ball valve assembly instructions", "the valve". A kind may end in
# "assembly" ("tiller tine assembly TTA2"); "assembly" alone is no kind (clean_kind).
_KIND_EDGE = re.compile(
    rf"^(?:(?:the|a|an|for|of)\s+)+|(?:\s+(?:{_DOC_WORDS}|for|of|the|and|with|to))+$", re.IGNORECASE
)
_DEFAULT_NAMES = re.compile(
    r"^(?:sheet|tabelle|feuil|hoja|foglio|blad|arkusz|book|mappe|document|doc|untitled|table|tab|page)\s*\d*$",
    re.IGNORECASE,
)
MAX_TITLE_WORDS = 8


@dataclass
class Name:
    """What a line says about a product: `id` None for a family line (kind only)."""

    id: Optional[str]
    kind: Optional[str]  # None when the line names no kind
    title: str  # the line without markup
    strong: bool  # a heading, a labelled line or "Assembly process for ...": a plain title line is weak
    notes: list[str] = field(default_factory=list)

    @property
    def family(self) -> bool:
        return self.id is None


def product_key(product_id: str) -> str:
    """The key two spellings of one product ID share ('BV40' and 'bv40')."""
    return unicodedata.normalize("NFKC", product_id).strip().casefold()


def is_id_token(token: str) -> bool:
    return (
        any(c.isdigit() for c in token)
        and bool(_HAS_LETTER.search(token))
        and not _MEASURE.match(token)
        and not _REVISION_TOKEN.match(token)
        and not _PLACE_TOKEN.match(token)
    )


def _no_product(token: str) -> bool:
    """An ID-shaped token that names no product when another token does: a rating (IP65, DN25), a size
    (6x50), a document number (WI-114)."""
    return bool(_RATING.fullmatch(token) or _DOC_NUMBER.match(token) or _DIMENSION.match(token))


def _formula(token: str) -> bool:
    """A formula or a thread (CO2, H2O, M8): a word of a kind, not an ID, when another token is the ID."""
    return bool(_FORMULA.match(token) or _FORMULA_AS_WRITTEN.match(token))


def name_line(line: str, heading: bool = False) -> Optional[Name]:
    """The product (or product family) a document line names, or None.

    `heading` says the layout marks the line as a heading (a Word heading style); Markdown
    '#' headings and bold lines are recognised here. A plain line counts only when it is short
    (at most MAX_TITLE_WORDS words), is no sentence and holds an ID token: a weak reading the
    readers use only where nothing stronger names the product.
    """
    s = line.strip()
    if not s or len(s) > 300:
        return None
    m = re.match(r"^(#{1,6})\s*(.*?)\s*#*\s*$", s)
    if m:
        heading, s = True, m.group(2)
    m = re.match(r"^(\*\*|__)(.+)\1$", s)
    if m:
        heading, s = True, m.group(2)
    if heading:
        s = re.sub(r"^\d+(?:\.\d+)*\.?\s+", "", s)  # "## 2. Hydraulic cylinder HC2"
    s = re.sub(r"[*`]+", "", s).strip()
    if not s:
        return None
    title = s
    strong = heading
    allow_numeric = False
    m = _LABEL.match(s)
    if m:
        label = re.sub(r"[.#]", " ", m.group("label").lower())
        label = " ".join(label.split())
        value = m.group("value").strip()
        if len(_strip_decoration(value).split()) > MAX_TITLE_WORDS or re.search(r"[.!?]\s+\S", _strip_decoration(value)):
            return None  # a sentence after a colon: a step's description, not a name
        if value.endswith(".") and not re.search(r"\d", value.split()[-1]):
            return None
        if label in FAMILY_LABELS:
            parsed = _parse(value, allow_numeric=True)
            if parsed and not parsed[0] and _only_id(value):  # "Type: HC2" names the product itself
                return Name(parsed[1], None, title, True, parsed[2])
            kind = clean_kind(value)
            return Name(None, _singular_kind(kind), title, True) if kind else None
        if label in PRODUCT_LABELS:
            parsed = _parse(value, allow_numeric=True)
            return Name(parsed[1], parsed[0], title, True, parsed[2]) if parsed else None
        if _DOC_LABEL.match(label):
            parsed = _parse(value, allow_numeric=False) or _parse(
                _DOC_LABEL.sub("", m.group("label")).strip() + " " + value, allow_numeric=False
            )
            return Name(parsed[1], parsed[0], title, True, parsed[2]) if parsed else None
        if not heading:
            return None  # "Install socket part: ...", "Tool: ...": a step or a field, not a name
    m = _DOC_PREFIX.match(s)
    if m and len(s) > m.end():
        s, strong, allow_numeric = s[m.end():], True, True
    if not strong:
        if (not _title_length(s) or re.search(r"[.,;!?]$", s) or re.search(r"[|\t:]", s)
                or re.match(r"^\d+\s*[.)]\s", s)):
            return None
    elif re.search(r"\.$", s) and not heading:
        # "Assembly process for connector k5." is a heading; "... for the connector is below." is not.
        if not re.search(r"\d", s.split()[-1]):
            return None
    if len(s.split()) > 3 * MAX_TITLE_WORDS:
        return None
    parsed = _parse(s, allow_numeric)
    if not parsed:
        return None
    kind, pid, notes = parsed
    if not strong and re.match(rf"^{re.escape(pid)}\s*[–—]|^{re.escape(pid)}\s+-+\s", s):
        strong = True  # "HC2 — double-acting hydraulic cylinder": the ID opens the line
    if not strong and kind and len(kind.split()) > 5:
        return None
    return Name(pid, kind, title, strong, notes)


def is_label(text: str) -> bool:
    """Whether a text is a label of a name by itself ('Routing sheet', 'Product', 'Product family', 'Work instruction'):
    a cell that holds it and a cell beside it that holds the value read as 'label: value'."""
    label = " ".join(re.sub(r"[.#]", " ", text.strip().rstrip(":\uff1a").lower()).split())
    return bool(label) and (label in PRODUCT_LABELS or label in FAMILY_LABELS
                            or bool(re.fullmatch(rf"(?:{_DOC_WORDS})", label, re.IGNORECASE)))


def _title_length(s: str) -> bool:
    """Whether a plain line is short enough for a title: the name, and a description after a dash.

    The name (up to the piece that holds the ID) has at most MAX_TITLE_WORDS words, not counting
    decoration ('Circuit breaker MCB6 (line 3, rev. 2)'); what follows a dash after it describes the
    product ('Centrifuge rotor CTR9 - swing-out rotor, 6 x 50 ml', 'Orbital shaker OSP5 — 230 V, 4 kg
    load') and may have as many again, if it names no other product and is no sentence.
    """
    bare = _strip_decoration(s)
    words = bare.split()
    if len(words) <= MAX_TITLE_WORDS:
        return True
    pieces = re.split(r"\s+[-–—]+\s+|\s*[–—]+\s*", bare)
    for n, piece in enumerate(pieces):
        tokens = [t.group(0) for t in _TOKEN.finditer(piece)]
        if any(is_id_token(t) and not _no_product(t) for t in tokens):
            name, rest = pieces[: n + 1], pieces[n + 1:]
            break
    else:
        return False
    described = " ".join(rest)
    if not rest or len(" ".join(name).split()) > MAX_TITLE_WORDS or len(described.split()) > MAX_TITLE_WORDS:
        return False
    if re.search(r"[.!?]\s+\S", described):
        return False
    return not any(is_id_token(t.group(0)) and not _no_product(t.group(0)) for t in _TOKEN.finditer(described))


def split_name(text: str) -> tuple[Optional[str], str]:
    """(kind or None, ID) of a product named in a cell, a sheet or a heading: 'ball valve bv40' -> ('ball valve', 'bv40').

    A value with no ID token is the ID as written ('Widget').
    """
    t = " ".join(text.split())
    parsed = _parse(t, allow_numeric=True)
    if parsed:
        return parsed[0], parsed[1]
    return None, t


def name_from_file(source: str) -> Optional[tuple[Optional[str], str]]:
    """(kind, ID) from a file name such as 'prv1.csv', 'ball_valve_bv40.xlsx' or 'HC2-routing.csv'; None if it names none."""
    stem = PurePath(source).stem
    return name_from_label(stem)


def name_from_label(text: str) -> Optional[tuple[Optional[str], str]]:
    """A file stem or a sheet name: (kind, ID) or None ('Sheet1', 'routing', 'Tabelle2' name no product)."""
    text = text.strip()
    if not text or _DEFAULT_NAMES.match(text):
        return None
    if _DOC_NUMBER.match(text):
        return None  # 'WI-114.docx': the document's number
    if "_" not in text and _TOKEN.fullmatch(text) and (is_id_token(text) or text.isdigit()):
        pieces = text.split("-")
        ids = [p for p in pieces if is_id_token(p)]
        if len(ids) == 1 and all(p == ids[0] or p.isalpha() for p in pieces):
            return None, ids[0]  # 'HC2-routing'; 'PRV-1' stays whole
        return None, text
    spaced = re.sub(r"[_\s]+", " ", text)
    parsed = _parse(spaced, allow_numeric=False)
    if parsed is not None and _DOC_NUMBER.match(parsed[1]):
        return None  # 'WI-114_portafilter.docx' is the document's number, not a product
    if parsed is None and "-" in spaced:
        parsed = _parse(re.sub(r"-", " ", spaced), allow_numeric=False)
    if parsed is None:
        return None
    return parsed[0], parsed[1]


def clean_kind(text: str) -> Optional[str]:
    """'Hydraulic Cylinders' -> 'hydraulic cylinders'; articles, markup and document words dropped.

    What follows a comma is decoration ('safety relay, 24 V DC', 'room thermostat, wall mounted'),
    and so is a rating ('24 V DC', '230 V', 'IP65'): the kind is the first piece that is left.
    """
    t = _strip_decoration(text)
    t = " ".join(w for w in t.split() if not _DOC_NUMBER.match(w.strip(",;:")))
    t = _DOC_PREFIX.sub("", t)  # "Work instruction WI-114 for ball valve" once the number is out
    t = next((piece for piece in (_RATING.sub(" ", p) for p in re.split(r"[,;]", t)) if _HAS_LETTER.search(piece)), "")
    t = re.sub(r"[^\w\s/&'-]+", " ", t)
    t = " ".join(t.split())
    prev = None
    while prev != t:
        prev, t = t, _KIND_EDGE.sub("", t).strip(" -/&")
    t = _lower_kind(t)  # lower case but for words written in capitals (DC, LED, CO2, M8)
    if re.fullmatch(rf"(?:(?:{_DOC_WORDS}|assembly)\s*)+", t, re.IGNORECASE):
        return None
    return t or None


# ---------------------------------------------------------------------------- parsing

# A word written in capitals: an acronym or a formula ('DC', 'LED', 'CO2', 'AC/DC', 'USB-C').
_ACRONYM = re.compile(r"(?=(?:[^A-Z]*[A-Z]){2}|[^\W_]*\d)[A-Z0-9]+(?:[./+-][A-Z0-9]+)*")


def _lower_kind(kind: str) -> str:
    """A kind in lower case, but for a word written in capitals ('DC isolator switch', 'LED curing light').

    A kind written all in capitals ('HYDRAULIC CYLINDER') is lower-cased as a whole.
    """
    words = kind.split()
    if len(words) > 1 and not any(c.islower() for c in kind):
        return kind.lower()
    # A capital letter that names a shape keeps its case: 'T-track', 'O-ring', 'U-bolt'.
    return " ".join(w if (_ACRONYM.fullmatch(w) and not w.isdigit()) or re.fullmatch(r"[A-Z]-[^\W\d_][\w-]*", w)
                    else w.lower() for w in words)



def _singular_kind(kind: str) -> str:
    """A family is often plural ('hydraulic cylinders'); a product's kind is singular."""
    words = kind.split()
    last = words[-1]
    if len(last) > 4 and last.endswith("ies"):
        last = last[:-3] + "y"
    elif len(last) > 4 and last.endswith(("ches", "shes", "sses", "xes")):
        last = last[:-2]
    elif len(last) > 3 and last.endswith("s") and not last.endswith(("ss", "us", "is")):
        last = last[:-1]
    return " ".join(words[:-1] + [last])


def _strip_decoration(text: str) -> str:
    t = text
    for pattern in _DECORATION:
        t = pattern.sub(" ", t)
    return " ".join(t.split()).strip(" .,;:")


def _only_id(text: str) -> bool:
    return bool(_TOKEN.fullmatch(_strip_decoration(text)))


def _parse(text: str, allow_numeric: bool) -> Optional[tuple[Optional[str], str, list[str]]]:
    """(kind, id, notes) of a name; None if it has no ID token.

    Parentheses are decoration ('(rev. C)', '(draft)', '(24 V DC)') unless nothing else gives the
    kind or the ID: 'HG3 (concealed cabinet hinge)' has the kind in them, 'Concealed cabinet hinge
    (HG3)' the ID.
    """
    parsed = _parse_plain(text, allow_numeric)
    groups = [g for g in (_strip_decoration(g) for g in re.findall(r"\(([^()]*)\)", text)) if g]
    if parsed is None:
        # 'Concealed cabinet hinge (HG3)': the one ID is in the parentheses that end the name.
        last = [g for g in re.finditer(r"\(([^()]*)\)", text) if _strip_decoration(g.group(1))]
        if not last or _strip_decoration(text[last[-1].end():]):
            return None
        inner = _strip_decoration(last[-1].group(1))
        if not any(is_id_token(t.group(0)) for t in _TOKEN.finditer(inner)):
            return None
        return _parse_plain(f"{text[: last[-1].start()]} — {inner}", allow_numeric)
    if parsed[0] is None:
        for g in groups:
            if not any(is_id_token(t.group(0)) for t in _TOKEN.finditer(g)) and not g.lower() in _ROLE_WORDS:
                kind = clean_kind(g)
                if kind:
                    return kind, parsed[1], parsed[2]
    return parsed


# Parentheses that say what a part does, not what it is.
_ROLE_WORDS = {"base", "base part", "reference", "assembly", "assembly part", "tooling", "fixture", "left", "right",
               "lh", "rh", "left-hand", "right-hand", "left hand", "right hand", "spare", "kit", "new", "old"}


def _is_reference(before: list[str]) -> bool:
    """Whether the words before a token make it a reference, not a product ID ('step 10', 'see table T1', 'ISO 9001').

    A word such as 'table', 'line', 'cell' or 'station' opens a reference where it opens the
    name or follows a word that leads one ('see', 'per', 'work'); after a word of a kind it is
    the kind's last word and the token is the product's ID ('Bedside table NST2').
    """
    if not before or before[-1].lower().rstrip(".") not in _NOT_BEFORE:
        return False
    if len(before) == 1:
        return True
    lead = before[-2].lower().rstrip(".")
    is_word = bool(re.fullmatch(r"[^\W\d_]{2,}(?:-[^\W\d_]+)*", lead))
    return not is_word or lead in _REFERENCE_LEAD or lead in _NOT_BEFORE


_KIND_WORDS = re.compile(r"\s+(?:[^\W\d_]+(?:[-'][^\W\d_]+)*\s+)*")


def _in_kind(segments: list[str], found: list[tuple[int, re.Match]], i: int) -> bool:
    """Whether ID token i is a word of a kind: in its segment, kind words lead from it to the next ID token.

    'Room CO2 sensor CRS7', 'Room VOC2 sensor CRS7': the ID ends the kind, so the token before it is the
    kind's. A formula or a thread needs no word between ('Hex bolt M8 HB8'); a word that leads a phrase does
    ('Seal kit SK4 for hydraulic cylinder HC2' names two products).
    """
    k, m = found[i]
    nxt = next((f for j, (seg, f) in enumerate(found) if j > i and seg == k), None)
    if nxt is None:
        return False
    between = segments[k][m.end(): nxt.start()]
    if not _KIND_WORDS.fullmatch(between):
        return False
    words = [w.lower() for w in between.split()]
    if any(w in _REFERENCE_LEAD or w in _NOT_BEFORE for w in words):
        return False
    return bool(words) or _formula(m.group(0))


def _parse_plain(text: str, allow_numeric: bool) -> Optional[tuple[Optional[str], str, list[str]]]:
    s = _strip_decoration(text)
    if not s:
        return None
    segments = [seg.strip() for seg in _SEGMENTS.split(s) if seg and seg.strip()]
    found: list[tuple[int, re.Match]] = []
    for k, seg in enumerate(segments):
        before: list[str] = []
        for m in _TOKEN.finditer(seg):
            token = m.group(0)
            if is_id_token(token) and not _is_reference(before):
                found.append((k, m))
            before.append(token)
    if not found and allow_numeric and segments:  # a name of separators only has no segment (found by fuzzing)
        last = segments[-1]
        tokens = list(_TOKEN.finditer(last))
        if tokens and tokens[-1].group(0)[0].isdigit() and tokens[-1].end() == len(last.rstrip(" .:")):
            if not _is_reference([t.group(0) for t in tokens[:-1]]):
                found.append((len(segments) - 1, tokens[-1]))
    if not found:
        return None
    # Which token is the ID (one rule for every layout): a token that names no product ('IP65 relay RK2',
    # 'SOP-0042 Ball valve bv40', '6x50') and a token that is a word of the kind ('Room CO2 sensor CRS7') give
    # way to one that is neither; otherwise the first is taken.
    in_kind = [_in_kind(segments, found, i) for i in range(len(found))]
    order = sorted(range(len(found)), key=lambda i: 2 if _no_product(found[i][1].group(0)) else int(in_kind[i]))
    k, m = found[order[0]]
    pid = m.group(0)
    seg = segments[k]
    kind = clean_kind(seg[: m.start()])
    if not kind:
        after = seg[m.end():]
        kind = clean_kind(after) if not any(is_id_token(t) for t in after.split()) else None
    if not kind:
        for j in (k + 1, k - 1):
            if 0 <= j < len(segments) and not any(is_id_token(t.group(0)) for t in _TOKEN.finditer(segments[j])):
                kind = clean_kind(segments[j])
                if kind:
                    break
    notes = []
    # Noted: every other ID token, unless it names no product or is a formula or a thread written in the kind
    # ('Room CO2 sensor CRS7' names one product; 'Room VOC2 sensor CRS7' may name VOC2).
    others = list(dict.fromkeys(
        f.group(0) for i, (_, f) in enumerate(found) if i != order[0] and product_key(f.group(0)) != product_key(pid)
        and not _no_product(f.group(0)) and not (in_kind[i] and _formula(f.group(0)))
    ))
    if others:
        notes.append(f"{text.strip()!r} names {pid} and {', '.join(others)}; read as product {pid}")
    return kind, pid, notes


def family_kind(kind: Optional[str], family: Optional[str], title: Optional[str], where: str = "") -> tuple[Optional[str], list[str]]:
    """(the product's kind, notes) from the kind its name gives and the kind a 'Product family:' line gives.

    Issue 12 §1: a name without a kind ('Product: HG3') takes the family's. A name with a kind keeps it:
    the family line says what the product belongs to, the name what it is. Where one kind ends in the other
    ('full-extension drawer slide' in the family 'drawer slides'; 'cylinder HC2' in the family 'hydraulic
    cylinders') they agree and the longer one is kept; where they differ ('Collector header fitting CHF6'
    over 'Product family: solar collector hydraulics') the name's kind is kept and a note says so, for
    `kb ingest` and `kb validate`. `where` says where the family line is ('line 3', "'Routing'!A2").
    """
    if not family:
        return kind, []
    if not kind or kind == "product":
        return family, []
    a, b = _singular_kind(kind).casefold().split(), family.casefold().split()
    if a[-len(b):] == b:
        return kind, []
    if b[-len(a):] == a:
        return family, []
    at = f" ({where})" if where else ""
    named = f"the title {title!r}" if title else "the product's name"
    return kind, [f"{named} names the kind {kind!r}, but the product family line{at} names {family!r}; "
                  f"read as kind {kind!r}"]
