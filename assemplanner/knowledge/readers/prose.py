"""Reader for unnumbered prose steps (the layout of the paper's data_connector.txt).

Layout (issue 2, reader 2; paper §3.2, knowledge extraction from process documents)::

    Assembly process for connector cm1

    Install socket part: single positive sheet-type socket part p44 sequentially into
    insulator core p76. The insulator core is the base part, and the positive sheet-type
    socket part is the assembly part.
    High-pressure air blow.

A line that names a product opens it (naming.py): "Assembly process for <kind> <id>", a
Markdown heading ("# Work instruction: hydraulic cylinder HC2", "## HC2 — double-acting
hydraulic cylinder"), "Product: HC2", or a plain title line ("Ball valve bv40 (rev. C)"): before the
first product anywhere, below a product's steps after a blank line and right above a step, if it is
no step itself (_title); a "Product family:" line gives it its kind where its name gives none
(naming.family_kind). Every other non-empty line after it is one step, numbered from 1; a line
with nothing of a step in it (no word, as in a block of base64) is refused with its line number, and separator lines ("-----") are skipped. The operation is the text before the first colon (a line with
no colon is an operation with no description). Every part ID `pNN` becomes a part usage
named by the noun phrase the step gives it; role sentences ("X is the base part, and Y is
the assembly part", "The inspection plate is the tooling", "The connector is the product")
set roles, also for parts named without an ID; parts introduced by "using ..." with an ID
are tooling unless a role sentence says otherwise; ID-less tools after "using" or "on a"
become the step's tools (a list after "using" ends where a new clause begins: "using a hex key
and slide the drawer onto the runners" names one tool), and so do those placed "on the", "with the"
or "with a" thing a tool's noun ends ("place the product on the test fixture"), the one "in"/"into the"
that a tool's noun ends ("in the withstand voltage continuity tester"), and the fixture, nest, jig, rig or
press a step puts the work "into the" or "in the" ("lay the housing into the assembly fixture"; not a part
with an ID). A quantity is a leading count (common.split_count, the rule of every reader): "4 M4 x 12 Torx
screws p3709" is 4 of "M4 x 12 Torx screws", "100 mm cutting blade p3766" has none. The object of a
fitting verb that opens a clause ("install", "assemble", "press-fit": "and assemble stainless steel
I hexagon nuts", "press-fit two M5 square nuts") is a part usage without an ID; the work piece, the
product and a pronoun are none. Nothing is invented: a role the text does not state stays None.

A sentence that opens with a field's label is that field, as in the numbered layout: "Time: 45 s."
(or "Duration: 1.5 min.") is the step's time, "Tools: hex key and mallet." its tools, "After: 2." its
predecessors; such a sentence on a line of its own belongs to the step above it, and an unreadable
time is an error with its line. A tool list runs over "A, B and C" and ends where a clause begins
("using a straightedge and make sure the faces are flush" names one tool). Above a product's first
"Operation: ..." step, a sentence that is no operation's name ("Two rail sections are joined on the
bench before ...": longer than a title or with a finite verb, and not opened by an instruction verb)
is kept as a note with a warning, not read as step 1.
"""

from __future__ import annotations

import re
from typing import Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import PartUsage, Product, Step
from assemplanner.knowledge.optypes import classify
from assemplanner.knowledge.readers.common import (NOTE_LABEL, _COUNT_WORDS, is_count, number_value, parse_refs, parse_time,
                                                   shortened, split_count)
from assemplanner.knowledge.readers.naming import MAX_TITLE_WORDS, family_kind, name_line

NAME = "prose"

PART_ID = re.compile(r"(?<![A-Za-z0-9_])p\d+(?![A-Za-z0-9_])", re.IGNORECASE)  # also between CJK characters
NUMBERED = re.compile(r"^\s*(?:step\s+)?\d+\s*[.)]\s+\S", re.IGNORECASE)
# Sentence ends: a period, ! or ? followed by space or end; never the point of "0.5 mm".
SENTENCE_END = re.compile(r"(?<=[.!?])\s+(?=\S)")

# Words that end a part's noun phrase when walking back from its ID: prepositions,
# conjunctions, determiners and the verbs that open an instruction.
_BOUNDARY = {
    "into", "onto", "in", "on", "at", "to", "from", "with", "using", "under", "over", "of", "by",
    "for", "and", "or", "then", "via", "through", "inside", "onto", "between", "below", "above",
    "sequentially", "respectively", "until", "while", "after", "before", "per",
    "the", "a", "an", "each", "every", "single", "all", "both", "its", "their", "this", "that",
    "is", "are", "be", "use",
}
_VERBS = {
    "install", "place", "press", "press-fit", "pressfit", "snap-fit", "snap", "tighten", "pre-tighten",
    "assemble", "insert", "mount", "fit", "put", "push", "pull", "inspect", "check", "test", "mark",
    "immerse", "observe", "apply", "pre-install", "attach", "remove", "take", "break", "solder",
    "rotate", "twist", "load", "clamp", "hold", "lubricate", "grease", "fix", "fasten", "weld",
    "connect", "mate", "align", "secure", "screw", "thread", "engage", "seat", "drive", "add",
    "verify", "measure", "clean", "blow", "dip", "coat", "glue", "rivet", "crimp", "cut", "wrap",
    "position", "locate", "set", "lay", "slide", "feed", "pick", "pickup", "off",
}
_ROLE_WORDS = [
    (re.compile(r"^(?:base|reference|datum)(?:\s+parts?)?$"), "base"),
    (re.compile(r"^assembly\s+parts?$|^assembled\s+parts?$"), "assembly"),
    (re.compile(r"^(?:tooling|toolings|tools?|fixtures?|jigs?)$"), "tooling"),
    (re.compile(r"^(?:finished\s+)?products?$"), "product"),
]
_ROLE_CLAUSE = re.compile(
    r"^(?:and\s+|while\s+|whereas\s+)?(?P<subj>.+?)\s+"
    r"(?:is|are|serves?\s+as|acts?\s+as|is\s+used\s+as|are\s+used\s+as|functions?\s+as)\s+(?:the|a|an)\s+"
    r"(?P<role>[a-z][a-z -]*?)\s*$",
    re.IGNORECASE,
)
# "tighten with a torque wrench", "place the product on the test fixture", "in the continuity tester", "lay the
# housing into the assembly fixture": a tool, when the phrase ends in a tool's name ("on a X" names a tool whatever
# X is); "into the insulator" names a part.
_PLACE_PHRASE = re.compile(r"\b(?P<prep>with|in|into|inside|on|onto)\s+(?P<det>an?|the)\s+(?P<body>[^;:,]*)", re.IGNORECASE)
_TOOL_NOUNS = {
    "wrench", "screwdriver", "press", "gauge", "tool", "fixture", "hammer", "mallet", "iron", "gun", "jig", "tester",
    "driver", "key", "pliers", "tweezers", "punch", "crimper", "cutter", "meter", "microscope", "camera", "nutrunner",
    "nest", "rig",
}
_USING = re.compile(r"\busing\s+(?P<body>[^;:]*)", re.IGNORECASE)
_ITEM_END = re.compile(
    r"\s+(?:to|for|until|into|onto|then|while|from|at|so|in|on|and\s+then|pointing|ensuring|with|using)\s.*$", re.IGNORECASE
)
_PAREN = re.compile(r"\s*\([^)]*\)")


def _heading(line: str, preamble: bool):
    """The product a line names: any strong name; a plain title line only before the first product."""
    if NUMBERED.match(line):
        return None
    name = name_line(line)
    if name is None or not (name.strong or preamble):
        return None
    return name


def _title(lines: list[str], i: int) -> bool:
    """Whether line i (from 0), a plain title line below another product's steps, opens the next product.

    As in the Markdown and numbered readers, a plain title line ('Cabinet door damper CDD3 - assembly
    instruction', read by naming.name_line) names a product when it stands right above its steps: after a
    blank line or a separator, with a step line next (a labelled note, a separator or a 'Product family:'
    line may come between). A line that looks like a step itself (an operation and a colon, a part ID, an
    instruction verb first: 'Check continuity with tester T5') stays a step, and so does a bare ID with no kind.
    """
    if _prose_step_like(lines[i]) or (i > 0 and lines[i - 1].strip() and not _SEPARATOR_LINE.match(lines[i - 1].strip())):
        return False
    name = name_line(lines[i])
    first = re.sub(r"^[\W_]+|[\W_]+$", "", lines[i].split()[0])
    if name is None or name.family or not name.kind or _verb(first):
        return False
    for raw in lines[i + 1:]:
        line = raw.strip()
        if not line or _SEPARATOR_LINE.match(line) or NOTE_LABEL.match(line):
            continue
        name = _heading(line, preamble=False)
        if name is not None and name.family:
            continue
        return name is None and _prose_step_like(line)
    return False


def detect(text: str) -> float:
    """Confidence (0..1) that `text` is in this layout: headings, then unnumbered step lines."""
    lines = [ln for ln in text.splitlines() if ln.strip()]
    heads = [_heading(ln, False) for ln in lines]
    headings = [ln for ln, h in zip(lines, heads) if h is not None and not h.family]
    weak = False
    if not headings:
        # A plain title line ('Bedside cabinet NST2') names the product when nothing stronger does, as
        # read() takes it: a title opens the document (a line or two of letterhead may come first), and
        # the lines below it must look like steps (an operation and a colon, a part ID).
        first = None
        for k, ln in enumerate(lines[:_TITLE_WITHIN]):
            h = _heading(ln, True)
            if h is not None and not h.family:
                first = k
                break
            if _prose_step_like(ln):
                break
        if first is None:
            return 0.0
        steps = [ln for ln, h in zip(lines[first + 1:], heads[first + 1:]) if h is None and not NOTE_LABEL.match(ln.strip())]
        if not steps or sum(1 for ln in steps if _prose_step_like(ln)) * 2 < len(steps):
            return 0.0
        weak = True
    else:
        # A labelled note ('Note: wear gloves.') is no step of either layout: it does not count towards unnumbered steps.
        steps = [ln for ln, h in zip(lines, heads) if h is None and not NOTE_LABEL.match(ln.strip())]
    if not steps:
        return 0.2
    numbered = sum(1 for ln in steps if NUMBERED.match(ln))
    tabular = sum(1 for ln in steps if ln.count("|") >= 2 or ln.count("\t") >= 2 or ln.count(",") >= 4 and ":" not in ln)
    fielded = sum(1 for ln in steps if re.search(r"\b(?:Tool|Part|Time|After)s?:\s", ln))
    if numbered > len(steps) / 2 or tabular > len(steps) / 2:
        return 0.1
    score = 0.8
    if any(_is_role_sentence(s) for ln in steps for s in _sentences(ln)):
        score = 0.95
    if fielded > len(steps) / 2:
        score -= 0.4
    if weak:
        score -= 0.1  # below a step table's layouts: a title line over a table is theirs
    return round(score, 2)


_TITLE_WITHIN = 3  # a plain title line is one of the document's first three lines
_FIELD_LINE = re.compile(r"^\s*(?:[-*\u2022\u2013]\s+)?(?:tools?|parts?|time|duration|after|predecessors?)\s*:", re.IGNORECASE)
_OPERATION_COLON = re.compile(r"^\s*(?:[-*\u2022\u2013]\s+)?[^:\uff1a]{1,60}[:\uff1a]\s*\S")


def _prose_step_like(line: str) -> bool:
    """An unnumbered 'Operation: description' line, or one that names a part ID; no field line ('Tool: ...')."""
    if NUMBERED.match(line) or _FIELD_LINE.match(line):
        return False
    return bool(_OPERATION_COLON.match(line) or PART_ID.search(line))


def _line_at(lineno: int) -> str:
    return f"line {lineno}"


# Words of a sentence that no operation's name holds: "Two rail sections are joined on the bench ...".
_FINITE = re.compile(r"\b(?:is|are|was|were|will|must|should|shall|can|may|has|have|does|do)\b", re.IGNORECASE)


def _intro_sentence(line: str) -> bool:
    """A line with no 'Operation:' colon and no part ID that reads as a sentence, not as an operation's name
    ('Laser marking.', 'High-pressure air blow.'): longer than a title, or with a finite verb, and not opened by an
    instruction verb ('Blow the housing clean before assembly.' is a step)."""
    if _OPERATION_COLON.match(line) or PART_ID.search(line):
        return False
    words = line.split()
    first = re.sub(r"^[\W_]+|[\W_]+$", "", words[0]) if words else ""
    if not first or _verb(first):
        return False
    return len(words) > _NAME_WORDS or bool(_FINITE.search(line))


_NAME_WORDS = MAX_TITLE_WORDS  # an operation's name is no longer than a title


def read(text: str, source: str, at=_line_at) -> list[Product]:
    """The products of a prose document; InputError(where=source:line) when there is none.

    `at` says where a line is in a note ('line 12'; the office readers: 'paragraph 12', 'page 2 line 7')."""
    text = text.lstrip("\ufeff")
    products: list[Product] = []
    current: Optional[Product] = None
    named_kind: Optional[str] = None  # the kind the current product's name gives
    lines = text.splitlines()
    for lineno, raw in enumerate(lines, start=1):
        line = raw.strip()
        if not line:
            continue
        name = _heading(line, preamble=True)
        if name is not None and name.family:
            if current is not None and not current.steps:
                # The name's own kind wins; a family naming another kind is noted (naming.family_kind).
                kind, notes = family_kind(named_kind, name.kind, current.title, at(lineno))
                current.kind = kind or "product"
                current.notes += notes
            continue
        if name is not None and (name.strong or current is None or (bool(current.steps) and _title(lines, lineno - 1))):
            current = Product(id=name.id, kind=name.kind or "product", title=name.title, line=lineno, notes=name.notes)
            named_kind = name.kind
            products.append(current)
            continue
        if current is None:
            continue  # a title or preamble before the first product heading
        if _SEPARATOR_LINE.match(line):
            continue
        if NOTE_LABEL.match(line):
            shown = shortened(line)
            current.notes.append(f"{at(lineno)} is read as a note, not a step: {shown!r}")
            continue
        # A bulleted list ("- Install ...", "• Install ...") is the same list of steps.
        body = re.sub(r"^(?:[-*\u2022\u2013]\s+)", "", line)
        if _FIELD_LINE.match(line):
            # "Time: 45 s." on a line of its own: a field of the step above it, never a step named "Time".
            if not current.steps:
                raise InputError(f"a field line before the first step of {current.id} (expected a step such as "
                                 f"'Fit seal: ...' above it): {shortened(line, 60)!r}", f"{source}:{lineno}")
            last = current.steps[-1]
            joined = last.text if re.search(r"[.;:]$", last.text) else last.text + "."
            step = _step(last.index, re.sub(r"^(?:[-*\u2022\u2013]\s+)", "", joined) + " " + body, last.line or lineno,
                         joined + " " + line, source)
            current.steps[-1] = step
            continue
        if not _has_words(body):
            shown = line if len(line) <= 40 else line[:37] + "..."
            raise InputError(
                f"this line has nothing of a step in it (no operation, part, tool or sentence): {shown!r}",
                f"{source}:{lineno}",
            )
        if not current.steps and _intro_sentence(body) and any(_prose_step_like(ln) for ln in lines[lineno:]):
            # "Two rail sections are joined on the bench before ...": a sentence above the first "Operation: ..." step
            # that is no operation's name is a note, as the numbered reader keeps one (a warning, never a step).
            current.notes.append(f"{at(lineno)} above the first step is read as a note, not a step: {shortened(line)!r}")
            continue
        current.steps.append(_step(len(current.steps) + 1, body, lineno, line, source))
    if not products:
        first = next((i for i, ln in enumerate(text.splitlines(), start=1) if ln.strip()), 1)
        raise InputError(
            "no product named: put a line naming it above its steps, e.g. 'Assembly process for connector cm1', "
            "'# Ball valve bv40' or 'Product: bv40'",
            f"{source}:{first}",
        )
    return products


_SEPARATOR_LINE = re.compile(r"^[\W_]{3,}$")
# A word of a sentence: letters (hyphens and apostrophes inside) in the case a word has, a short
# acronym, or a part ID; or text in a script without spaces (Chinese, Japanese, Korean).
_LETTERS = re.compile(r"^[^\W\d_]+(?:[-'][^\W\d_]+)*$")
_PART_OR_ACRONYM = re.compile(r"^(?:[A-Za-z]{1,3}\d+|[A-Z]{2,6})$")
_CJK = re.compile(r"[\u2e80-\u9fff\u3040-\u30ff\uac00-\ud7af]")


def _is_word(token: str) -> bool:
    if _CJK.search(token):
        return True
    if _PART_OR_ACRONYM.match(token):
        return True
    if not _LETTERS.match(token):
        return False
    rest = token[1:]
    return rest == rest.lower() or token.isupper() or len(token) <= 4


def _has_words(line: str) -> bool:
    """Whether a line has something of a step: real words, not a blob of base64 or symbols."""
    tokens = [t.strip(".,;:!?()[]\"'«»，。；：") for t in line.split()]
    words = [t for t in tokens if t and _is_word(t)]
    if not words:
        return False
    letters = sum(len(t) for t in tokens if t)
    return sum(len(w) for w in words) * 4 >= letters  # words are at least a quarter of the line


# ---------------------------------------------------------------------------- headings and steps


# A field written as a sentence of a step: "Time: 45 s.", "Duration: 1.5 min.", "Tools: hex key, mallet.", "After: 2."
_FIELD_SENTENCE = re.compile(r"^(?P<key>time|duration|tools?|after|predecessors?)\s*[:\uff1a]\s*(?P<value>\S.*)$", re.IGNORECASE)


def _step(index: int, line: str, lineno: int, raw: Optional[str] = None, source: str = "") -> Step:
    colon = re.search(r"[:\uff1a]", line)  # ':' or the full-width '：' of CJK text
    if colon:
        operation, description = line[: colon.start()].strip(), line[colon.end():].strip()
    else:
        operation, description = line.rstrip(". ").strip(), ""
    description, fields = _fields(description)
    where = f"{source}:{lineno}"
    body = description or ""
    parts, tools = _parts_and_tools(body, operation)
    for value in fields.get("tool", []):
        for item in re.split(r"\s*(?:[,;]|\band\b)\s*", value):
            _add_tool(tools, re.sub(r"^(?:an?|the)\s+", "", item.strip(), flags=re.IGNORECASE))
    duration = None
    for value in fields.get("time", []):  # a time given twice adds up, as a numbered step's sub-step times do
        seconds = parse_time(value, where)
        duration = seconds if duration is None else duration + (seconds or 0)
    predecessors = None
    if "after" in fields:
        predecessors = []
        for value in fields["after"]:
            for ref in parse_refs(value, where):
                if not ref.isdigit():
                    raise InputError(f"predecessor {ref!r} is not a step number", where)
                predecessors.append(int(ref))
    return Step(
        index=index,
        operation=operation,
        description=description,
        op_type=classify(operation, description),
        duration=duration,
        predecessors=predecessors,
        tools=tools,
        parts=parts,
        line=lineno,
        text=raw if raw is not None else line,
    )


def _fields(description: str) -> tuple[str, dict[str, list[str]]]:
    """(the description without its field sentences, the fields' values by key): 'Time: 45 s.' is the step's time.

    The prose layout names a step's parts and tools in its sentences; a sentence that opens with a field's label
    (Time, Duration, Tool(s), After, Predecessors) is that field, read as the numbered layout reads it, not text.
    """
    kept: list[str] = []
    fields: dict[str, list[str]] = {}
    for sentence in SENTENCE_END.split(description):
        m = _FIELD_SENTENCE.match(sentence.strip())
        if not m:
            kept.append(sentence)
            continue
        key = m.group("key").lower().rstrip("s")
        key = {"duration": "time", "predecessor": "after"}.get(key, key)
        fields.setdefault(key, []).append(m.group("value").strip().rstrip(".").strip())
    return " ".join(kept).strip(), fields


def _sentences(text: str) -> list[str]:
    return [s.strip().rstrip(".!?").strip() for s in SENTENCE_END.split(text) if s.strip()]


def _is_role_sentence(sentence: str) -> bool:
    return any(_role_of(c) for c in _clauses(sentence))


def _clauses(sentence: str) -> list[str]:
    return [c.strip() for c in re.split(r",\s*(?:and\s+)?|;\s*", sentence) if c.strip()]


def _role_of(clause: str) -> Optional[tuple[str, str]]:
    m = _ROLE_CLAUSE.match(clause)
    if not m:
        return None
    role_text = m.group("role").strip().lower()
    for pattern, role in _ROLE_WORDS:
        if pattern.match(role_text):
            return m.group("subj").strip(), role
    return None


# ---------------------------------------------------------------------------- parts, roles, tools


def _parts_and_tools(body: str, operation: str) -> tuple[list[PartUsage], list[str]]:
    sentences = _sentences(body)
    role_sentences = [s for s in sentences if _is_role_sentence(s)]
    plain = [s for s in sentences if s not in role_sentences]
    op_words = {w.lower() for w in operation.split()[:1]}

    usages: list[PartUsage] = []
    by_id: dict[str, list[PartUsage]] = {}
    for sentence in plain + role_sentences:
        for m in PART_ID.finditer(sentence):
            pid = m.group(0).lower()
            name, qty = _name_before(sentence[: m.start()], op_words)
            if not name:
                name = _name_after(sentence[m.end():])
            name = name or pid
            same = by_id.get(pid, [])
            if any(_same_name(u.name, name) for u in same) or (same and sentence in role_sentences):
                continue
            if same and name.lower() in ("model", pid):
                continue
            usage = PartUsage(name=name, part_number=pid, quantity=qty)
            usages.append(usage)
            by_id.setdefault(pid, []).append(usage)

    # "using X p68 and Y p67": parts with an ID that the step works with are its tooling.
    tools: list[str] = []
    for sentence in plain:
        sentence = _PAREN.sub("", sentence)
        for m in _USING.finditer(sentence):
            for item in _items(m.group("body")):
                ids = [i.lower() for i in PART_ID.findall(item)]
                if ids:
                    for pid in ids:
                        for u in by_id.get(pid, []):
                            u.role = "tooling"
                else:
                    _add_tool(tools, item)
        for m in _PLACE_PHRASE.finditer(sentence):
            items = _items(m.group("body"))
            if not items or PART_ID.search(items[0]):
                continue
            on_a = m.group("prep").lower() == "on" and m.group("det").lower() != "the"
            if on_a or items[0].split()[-1].lower() in _TOOL_NOUNS:
                _add_tool(tools, items[0])
                # "with a torque wrench and a hex key": an item after it that a tool's noun ends is a tool too.
                for item in items[1:]:
                    if not PART_ID.search(item) and item.split()[-1].lower() in _TOOL_NOUNS:
                        _add_tool(tools, item)

    # "install 2 screws p84 and assemble stainless steel I hexagon nuts": a part the step fits without an ID.
    for sentence in plain:
        for name, qty in _idless_objects(_PAREN.sub("", sentence)):
            if not any(_same_name(u.name, name) for u in usages):
                usages.append(PartUsage(name=name, quantity=qty))

    # Role sentences are the document's own word and override the "using" default.
    plain_words = {_singular(w) for w in re.findall(r"[^\W\d_][\w-]*", " ".join(plain).lower())}
    for sentence in role_sentences:
        for clause in _clauses(sentence):
            found = _role_of(clause)
            if not found:
                continue
            subject, role = found
            for name in _subjects(subject):
                target = _match_usage(name, usages)
                nameless = [u for u in usages if u.part_number and u.name.lower() == u.part_number and u.role is None]
                if (target is None and len(nameless) == 1 and not PART_ID.search(name) and not _idless_name(name)
                        and _singular(name.split()[-1].lower()) not in plain_words):
                    # "fit 2 x p1234 ... The screws are the assembly part.": the one part the step names only by its
                    # number is the one the sentence names, not another part without an ID.
                    target = nameless[0]
                    target.name = name
                if target is None:
                    target = _idless_usage(name)
                    usages.append(target)
                target.role = role
    return usages, tools


def _name_before(prefix: str, op_words: set[str]) -> tuple[str, Optional[float]]:
    """The noun phrase just before a part ID and the quantity that opens it ("install 6 springs")."""
    prefix = _PAREN.sub("", prefix)
    tail = re.split(r"[,;:()]", prefix)[-1]
    words = tail.split()
    out: list[str] = []
    qty: Optional[float] = None
    at_clause_start = True
    for k in range(len(words) - 1, -1, -1):
        bare = words[k].strip("\"'")
        low = bare.lower()
        if number_value(low) is not None and is_count(words, k):
            # A count ("6 springs", "4 M4 x 12 Torx screws"); a measure or a size ("100 mm", "M4 x 12") is of the name.
            number = number_value(low)
            qty = int(number) if number.is_integer() else number  # "6 springs" stays 6 in JSON, not 6.0
            at_clause_start = False
            while out and out[-1].lower() in _COUNT_WORDS:
                out.pop()  # "4 x M4 screws", "3 pcs washers"; "2 x p1234" names no part: named by its number
            break
        if low == "single":  # "single locking plate p30": one, as the document says
            qty = 1
            at_clause_start = False
            break
        # "sheet contact A p32": a capital A is a designation, not the article.
        if (low in _BOUNDARY and bare != "A") or re.fullmatch(r"\d+%", low):
            at_clause_start = False
            break
        out.append(bare)
    out.reverse()
    # Only a phrase that opens its clause can start with the instruction's verb
    # ("press-fit positioning plate p45"); after "into" a verb-like word is part of the
    # name ("into screw bottoming tooling p65").
    # The words after a count are the name: "2 grease nipples" (a verb before the count is not collected).
    if at_clause_start and qty is None:
        while len(out) > 1 and out[0].lower() in _VERBS | op_words:
            out.pop(0)
    return " ".join(out).strip(), qty


# Verbs that fit a part into the work piece: their object is a part, also where the document gives no ID.
_FIT_VERBS = r"install|assemble|insert|mount|fit|press-fit|pressfit|snap-fit|pre-install|attach"
# The verb opens a clause: it starts the sentence or follows "and", "then" or a comma ("press-fit fixture" after
# "using" is a tool's name, no instruction).
_FIT_OBJECT = re.compile(
    rf"(?:^|(?:^|[\s,])(?:and|then|also|first|next|finally)\s+|,\s*)(?:{_FIT_VERBS})\s+(?=(?P<rest>[^,;:]+))", re.IGNORECASE
)
# "press-fit AC contact 2 gently": an adverb ends the object ("assembly" is no adverb).
_ADVERB = re.compile(r"^[a-z]{3,}ly$(?<!bly)(?<!pply)(?<!mily)")
# What such a verb's object can be without naming a part: the work piece, the product, a pronoun.
_NOT_A_PART = re.compile(
    r"^(?:(?:the|a|an)\s+)?(?:products?|parts?|components?|connectors?|assembl(?:y|ies)|previous(?:\s+step)?\s+assembl(?:y|ies)|"
    r"work\s*pieces?|it|them|this|these|those|each|all|both)$",
    re.IGNORECASE,
)


def _idless_objects(sentence: str) -> list[tuple[str, Optional[int]]]:
    """Parts a fitting verb names without an ID: 'assemble stainless steel I hexagon nuts', 'press-fit two M5 square nuts'.

    The object runs from the verb (past a quantity or an article) to the first word that ends a
    noun phrase (_BOUNDARY, 'using'); an object that a part ID ends or that holds one is read by
    its ID, and the work piece or the product ('the product', 'the previous step assembly') is no part.
    The verb may have several objects joined by "and": "install terminal 1 and terminal 2", and "install
    terminal 1 into the pin part and terminal 2 into the pin part" (each object followed by its place);
    an "and" before a verb ("and press it home") opens a new clause instead.
    """
    out = []
    for m in _FIT_OBJECT.finditer(sentence):
        words = m.group("rest").split()
        pos, need_place = 0, False
        while pos < len(words):
            name, qty, stop, has_id = _object(words, pos)
            ends = stop < len(words) and words[stop - 1].endswith(".")
            placed = stop < len(words) and words[stop].lower() in _CLAUSE_PLACE
            text = " ".join(name)
            if need_place and not placed:
                break  # "... into the housing and the cover": the cover is the place's, not a second object
            if has_id:
                break  # an object with an ID is read by its ID (and so are the rest of its clause's)
            if name and not _NOT_A_PART.match(text) and not _verb(name[0]) and re.search(r"[^\W\d_]{3,}", text):
                out.append((text, qty))
            if ends or stop >= len(words):
                break
            if words[stop].lower() == "and":
                pos, need_place = stop + 1, False  # "terminal 1 and terminal 2 ..."
            elif placed:
                # "terminal 1 into the pin part and terminal 2 into the pin part": the next "and" of the clause
                nxt = next((k for k in range(stop + 1, len(words)) if words[k].lower() == "and"), None)
                if nxt is None or any(w.endswith(".") for w in words[stop:nxt]):
                    break
                pos, need_place = nxt + 1, True
            else:
                break
            if pos >= len(words) or _verb(words[pos].strip("\"'.,")) or words[pos].lower() in _CLAUSE_OBJECT - {"the", "a", "an"}:
                break  # "and press it home": a new clause
    return out


def _object(words: list[str], pos: int) -> tuple[list[str], Optional[float], int, bool]:
    """(name words, quantity, index of the word that ends it, whether it holds a part ID) of the object at words[pos]."""
    qty: Optional[float] = None
    k = pos
    if k < len(words):
        low = words[k].lower()
        count, _ = split_count(" ".join(words[k:]))
        if count is not None:
            qty = int(count) if count.is_integer() else count  # a count, as _name_before keeps it
            k += 1
            if k < len(words) - 1 and words[k].lower() in _COUNT_WORDS and not re.match(r"^\d+[x×]$", words[k - 1], re.I):
                k += 1  # "2 x spring", "3 pcs washer"
        elif low in ("the", "a", "an", "single"):
            qty = 1 if low == "single" else None
            k += 1
    name: list[str] = []
    while k < len(words):
        word = words[k]
        bare = word.strip("\"'.")
        low = bare.lower()
        if PART_ID.fullmatch(bare):
            return [], qty, k, True
        if (low in _BOUNDARY and bare != "A") or low == "using" or not bare or (name and _ADVERB.match(low)):
            break
        name.append(bare)
        k += 1
        if word.endswith("."):
            return name, qty, k, False
    return name, qty, k, False


def _name_after(suffix: str) -> str:
    """For "p80 contact press-fit tooling": the phrase after the ID, up to a boundary word."""
    words = re.split(r"[,;:()]", suffix)[0].split()
    out = []
    for word in words:
        if word.lower() in _BOUNDARY or PART_ID.fullmatch(word):
            break
        out.append(word)
    return " ".join(out)


def _same_name(a: str, b: str) -> bool:
    na, nb = _norm(re.sub(r"\bmodel\b", "", a)), _norm(re.sub(r"\bmodel\b", "", b))
    return na == nb or na.endswith(" " + nb) or nb.endswith(" " + na)


def _norm(name: str) -> str:
    words = re.sub(r"^(?:the|a|an)\s+", "", name.strip().lower()).split()
    return " ".join(_singular(w) for w in words)


def _singular(word: str) -> str:
    if len(word) > 3 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith(("ches", "shes", "sses", "xes")):
        return word[:-2]
    if len(word) > 2 and word.endswith("s") and not word.endswith("ss"):
        return word[:-1]
    return word


def _subjects(subject: str) -> list[str]:
    """'the positioning plate and contacts' -> ['positioning plate', 'contacts']."""
    subject = re.sub(r"^(?:the|a|an)\s+", "", subject.strip(), flags=re.IGNORECASE)
    pieces = [re.sub(r"^(?:the|a|an)\s+", "", p.strip(), flags=re.IGNORECASE) for p in re.split(r"\s+and\s+", subject)]
    return [p for p in pieces if p]


def _match_usage(name: str, usages: list[PartUsage]) -> Optional[PartUsage]:
    ids = [i.lower() for i in PART_ID.findall(name)]
    if ids:
        return next((u for u in usages if u.part_number == ids[0]), None)
    if re.fullmatch(r"(?:the\s+)?previous(?:\s+step)?\s+assembl(?:y|ies)", name, re.IGNORECASE):
        return next((u for u in usages if u.previous_assembly), None)
    target = _norm(name)
    exact = [u for u in usages if _norm(u.name) == target]
    if exact:
        return exact[0]
    # "the inspection plate" for "round hole inspection plate p4": the step's longer name.
    longer = [u for u in usages if u.part_number and _norm(u.name).endswith(" " + target)]
    if len(longer) == 1:
        return longer[0]
    return None


def _idless_name(name: str) -> bool:
    """Whether a role sentence's subject is the work piece or the product, not a part ('the previous step assembly')."""
    return bool(re.fullmatch(r"(?:the\s+)?previous(?:\s+step)?\s+assembl(?:y|ies)", name, re.IGNORECASE)
                or _NOT_A_PART.match(name))


def _idless_usage(name: str) -> PartUsage:
    if re.fullmatch(r"(?:the\s+)?previous(?:\s+step)?\s+assembl(?:y|ies)", name, re.IGNORECASE):
        return PartUsage(name="previous step assembly", previous_assembly=True)
    return PartUsage(name=name)


def _items(body: str) -> list[str]:
    """The items of a list after "using", "on a", "with a": "a hex key and a mallet" -> ['hex key', 'mallet'].

    The list ends at a comma, at a word that ends a noun phrase (_ITEM_END) and where a new clause
    begins: "using a hex key and slide the drawer onto the runners" names one tool.
    """
    body = _PAREN.sub("", body).strip()
    body = _comma_list(body)
    out = []
    for k, piece in enumerate(re.split(r"\s+and\s+", body)):
        if k and _opens_clause(piece):
            break
        piece = _ITEM_END.sub("", " " + piece.strip() + " ").strip()
        piece = re.sub(r"^(?:an?|the)\s+", "", piece, flags=re.IGNORECASE).strip()
        if piece:
            out.append(piece)
    return out


_CLAUSE_PLACE = {"into", "onto", "to", "in", "on", "until", "from", "through", "against", "over", "under", "at", "inside"}
_CLAUSE_OBJECT = {"the", "a", "an", "it", "them", "its", "their", "each", "all", "both", "this", "that", "these", "those",
                  "in", "on", "into", "onto", "up", "down", "off", "out", "over", "back", "home", "until", "to"}


def _verb(word: str) -> bool:
    """An instruction verb, also in its -ing form ('slide', 'tightening', 'fitting', 'placing')."""
    w = word.lower()
    if w in _VERBS:
        return True
    if len(w) > 5 and w.endswith("ing"):
        stem = w[:-3]
        return stem in _VERBS or stem + "e" in _VERBS or (len(stem) > 2 and stem[-1] == stem[-2] and stem[:-1] in _VERBS)
    return False


def _comma_list(body: str) -> str:
    """The list a comma does not end: "a hex key, a mallet and a torque wrench, fit ..." -> "a hex key and a mallet and a
    torque wrench"; else the text up to the first comma ("a hex key, then fit ...")."""
    pieces = body.split(",")
    for j in range(1, len(pieces)):
        piece = re.split(r"\s+(?:and|or)\s+", re.sub(r"^\s*(?:and|or)\s+", "", pieces[j]).strip())[0]
        if not piece or _opens_clause(piece) or _verb(piece.split()[0]) or re.match(r"^\d", piece):
            break
        if re.search(r"\s(?:and|or)\s", " " + pieces[j] + " "):  # the list's last item: "..., a mallet and a wrench"
            return " and ".join(re.sub(r"^\s*(?:and|or)\s+", "", p).strip() for p in pieces[: j + 1])
    return pieces[0]


# Words that do not stand inside a tool's name, after its first word: "make sure the rail faces are flush" is a clause.
_INSIDE_CLAUSE = {"the", "a", "an", "it", "them", "its", "their", "this", "that", "is", "are", "be", "was", "were"}


def _opens_clause(piece: str) -> bool:
    """Whether a piece after "and" in a list is a new clause ("slide the drawer onto the runners"), not an item.

    It opens with an instruction verb that an object or a particle follows ("slide the drawer",
    "press it in"), or that a part ID or a place follows ("fit cover p15", "slide drawer onto
    runners"); a verb before a bare noun is a tool's or a material's name ("solder wire",
    "press fit tool", "crimping pliers").
    """
    words = piece.split()
    if len(words) >= 3 and any(w.lower() in _INSIDE_CLAUSE for w in words[1:]):
        return True  # "make sure the rail faces are flush": a determiner or a verb inside is no tool's name
    if len(words) < 2 or not _verb(words[0]):
        return False
    if words[1].lower() in _CLAUSE_OBJECT:
        return True
    return bool(PART_ID.search(piece)) or any(w.lower() in _CLAUSE_PLACE for w in words[2:])


def _add_tool(tools: list[str], item: str) -> None:
    item = item.strip(" .")
    if item and item.lower() not in (t.lower() for t in tools):
        tools.append(item)
