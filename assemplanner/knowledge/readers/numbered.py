"""Reader for numbered text steps (the layout of the paper's data_valve.txt).

    Assembly Process for check valve cn1

    1. Install O-ring: push O-ring p175 into the plug groove. Tool: O-ring tool. Part: 1 O-ring p175, 1 plug p111.
    2. Install valve core: ... Tool: general tool. Part: 1 valve core p113. Time: 31 s. After: 1.

Fields after the description: Tool(s), Part(s), Time/Duration, After/Predecessors (any order).
A part list splits at ',' or ';', and at an 'and' between two items ("1 conical spring p143 and
subassembly from Process 5"); "subassembly from Process N" is step N's work piece (previous_assembly).
It gives no predecessor: the model's precedence is either the document's After fields or its order.
A step without a Part field has the parts its description names by ID ("push O-ring p169 into the
groove"), read as the prose reader reads them; with a Part field, that list is the step's parts.
A line that starts neither a step nor a product continues the step above it. A product is
named by a line that holds its ID (naming.py): "Assembly Process for check valve cn1",
"# Ball valve bv40 (rev. C)", "Product: HC2", "HC2 — hydraulic cylinder", or a plain title line
("Hydraulic cylinder HC2", "Print head carriage PHC4 (rev. B) - thermal head carriage") where the
Markdown reader takes one: right above a step, after a blank line or, for the first product, after
any letterhead line; a title that opens the document also over note lines down to step 1 (_title).
A "Product family:" line gives the product its kind where its name gives none (a name's own kind
wins, and a family naming another kind is noted: naming.family_kind); steps before any name belong to the product
the file name names.

Steps numbered 10, 20, 30 (or written "Op 10: ...") carry operation codes: they are numbered
by position and After names the codes, as in a routing sheet. Between a product's name and its
first step, a plain note line ("Note: wear gloves.", "All torques per drawing 4711.",
"Revision: C") is kept as a note of the product (a warning in `kb validate`); a line that starts
like a step but is not one ("3)Fit", "3 - Fit") is an error with its line, and so is a line with
nothing of a step in it (a blob of base64) there or among the steps. A "Total: 245 s" line is no
step.
"""

from __future__ import annotations

import re

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product, Step
from assemplanner.knowledge.optypes import classify
from assemplanner.knowledge.readers.common import (NOTE_LABEL, counts_before_units, numbers_are_codes, parse_part, shortened,
                                                   parse_refs, parse_time, split_parts)
from assemplanner.knowledge.readers.naming import _MEASURE, _no_product, family_kind, name_from_file, name_line
from assemplanner.knowledge.readers.prose import _has_words, _parts_and_tools

NAME_HINT = "name the product on a line above its steps, e.g. 'Assembly Process for check valve cn1', '# Ball valve bv40' or 'Product: bv40'"

NAME = "numbered"

STEP = re.compile(r"^\s*(?:step\s+)?(\d+)\s*[.):]\s+(.*\S)\s*$", re.IGNORECASE)
# "Op 10: Fit base: ...", "OP20 - Wire: ...", "Operation 30 Test: ...": a step with its operation code.
OP_STEP = re.compile(r"^\s*(?:op|operation)\.?\s*(\d+)\s*(?:[.):\-\u2013\u2014]\s*|\s+)(?=[^\W\d_])(.*\S)\s*$", re.IGNORECASE)
# A line that starts like a step but is not written as one: "3)Fit", "3 - Fit", "Step 3 Fit", "#3 Fit".
BROKEN_STEP = re.compile(r"^\s*(?:step\s*|#\s*)?\d+(?:\s*[.):\-\u2013\u2014]|\s)\s*\S|^\s*step\s*\d+", re.IGNORECASE)
# "Total: 245 s", "Total time 4 min", "Sum: 245 s": the steps added up, no step.
TOTAL = re.compile(r"^(?:grand\s+)?(?:total|sum)(?:\s+(?:time|work\s+content|cycle\s+time|duration))?\s*[:=]?\s*"
                   r"(\d[\d.,:]*\s*(?:s|sec|secs|seconds?|min|mins|minutes?|h|hours?)?)\.?$", re.IGNORECASE)
FIELD = re.compile(r"(?:(?<=[.;:])|^)\s*(tools?|parts?|time|duration|after|predecessors?)\s*:\s*", re.IGNORECASE)


def detect(text: str) -> float:
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines:
        return 0.0
    steps = sum(1 for ln in lines if _match(ln))
    headings = sum(1 for ln in lines if not _match(ln) and _strong(ln))
    if not headings:  # a plain title line ('Bedside table NST2') where read() takes one (_title)
        raw = text.splitlines()
        first = True  # before the first product
        for i, ln in enumerate(raw):
            if _match(ln.strip()):
                first = False
            elif _title(raw, i, first):
                headings, first = headings + 1, False
    if not headings:
        return 0.1 if steps else 0.0
    return min(1.0, steps / max(1, len(lines) - headings))


def _title(lines: list[str], i: int, first: bool = False) -> bool:
    """Whether line i (from 0) is a plain title line ('Print head carriage PHC4 (rev. B)') that read() takes as a product.

    The title is read by naming.name_line, as the Markdown reader's headings and title lines are, and it
    stands where the Markdown reader takes a plain title line (tabular.Namer): right above the steps (a
    separator, a labelled note or a 'Product family:' line may come between), after a blank line, or, for
    the first product (`first`), after any line of preamble; and a title that opens the document holds over
    the note lines below it down to the first step ('Wear gloves when handling the head.'), which read()
    keeps as the product's notes. Further down, a line right below a step continues that step.
    """
    line = lines[i].strip()
    if not line or _match(line):
        return False
    name = name_line(line)
    if name is None or name.family:
        return False
    if _next_is_step(lines, i + 1) and (i == 0 or not lines[i - 1].strip()):
        return True
    if not first or _no_product(name.id):
        return False  # a document's number ('Work instruction WI-114') over a letterhead or notes is no title
    if _next_is_step(lines, i + 1):
        return True
    return not any(ln.strip() for ln in lines[:i]) and _notes_then_step(lines, i + 1)


def _notes_then_step(lines: list[str], start: int) -> bool:
    """Whether a step follows lines[start:] with no other product name before it (only notes, whatever they say)."""
    for k in range(start, len(lines)):
        line = lines[k].strip()
        if not line:
            continue
        if _match(line):
            return True
        name = name_line(line)
        if name is not None and not name.family and (name.strong or _title(lines, k)):
            return False  # another line names the product
    return False


def _match(line: str):
    """(number, body, is an op code) of a step line, or None."""
    m = STEP.match(line)
    if m:
        return int(m.group(1)), m.group(2), False
    m = OP_STEP.match(line)
    if m:
        return int(m.group(1)), m.group(2), True
    return None


def _broken_step(line: str) -> bool:
    """'3)Fit', '3 - Fit', 'Step 3 Fit', '#3 Fit'; not a quantity such as '24 V DC supply required.'"""
    if not BROKEN_STEP.match(line):
        return False
    m = re.match(r"^\s*(\d+(?:[.,]\d+)?)\s+(\S+)", line)
    return not (m and _MEASURE.match(m.group(1) + m.group(2).rstrip(".,;:")))


def _is_note(line: str) -> bool:
    """A plain note ('Note: wear gloves.', 'All torques per drawing 4711.', 'Revision: C'), not a step and no junk."""
    if NOTE_LABEL.match(line):
        return True
    return len(line.split()) >= 2 and _has_words(line) and not _broken_step(line)


def _strong(line: str):
    name = name_line(line)
    return name if name is not None and name.strong else None


def _line_at(lineno: int) -> str:
    return f"line {lineno}"


def read(text: str, source: str, at=_line_at) -> list[Product]:
    """The products of a numbered document. `at` says where a line is in a note ('line 12'; the office readers give
    'paragraph 12' or 'page 2 line 7')."""
    products: list[Product] = []
    current: Product | None = None
    pending: list[tuple[int, int, str, bool]] = []  # (line, number, text, op code) of the current product's steps
    named_kind = None  # the kind the current product's name gives

    def flush() -> None:
        if current is not None:
            # 10, 20, 30 (or 'Op 10: ...') are operation codes, as in a routing sheet: steps by position.
            codes = any(op for *_, op in pending) or numbers_are_codes([str(n) for _, n, _, _ in pending])
            # '1 bar clamp block p6074' where every other part has a count: one bar clamp block.
            counted = counts_before_units([i for _, _, body, _ in pending for i in split_parts(_part_field(body))])
            current.steps = [_step(k if codes else n, body, ln, source, f"op {n}" if codes else None, counted)
                             for k, (ln, n, body, _) in enumerate(pending, start=1)]
            if codes:
                _codes_to_steps(current, pending, source)
            _resolve_order(current, source)

    lines = text.splitlines()
    for lineno, raw in enumerate(lines, start=1):
        line = raw.strip()
        if not line:
            continue
        m = _match(line)
        name = None if m else name_line(line)
        if name is not None and not name.strong and not name.family and not _title(lines, lineno - 1, current is None):
            name = None  # a plain line with an ID mid-text: part of a step or a note, not a title
        if name is not None and name.family:
            if current is not None and not pending:
                # The name's own kind wins; a family naming another kind is noted (naming.family_kind).
                current.kind, notes = family_kind(named_kind, name.kind, current.title, at(lineno))
                current.kind = current.kind or "product"
                current.notes += notes
            continue
        if name is not None:
            flush()
            pending = []
            current = Product(id=name.id, kind=name.kind or "product", title=name.title, line=lineno, notes=name.notes)
            named_kind = name.kind
            products.append(current)
            continue
        if current is None and m:
            named = name_from_file(source)
            if named is None:
                raise InputError(f"a numbered step before any product: {NAME_HINT}", f"{source}:{lineno}")
            current = Product(id=named[1], kind=named[0] or "product")
            named_kind = named[0]
            products.append(current)
        if current is None:
            continue  # a title or preamble before the first product
        if m:
            pending.append((lineno, m[0], m[1], m[2]))
        elif TOTAL.match(line):
            total = _total_note(line, lineno, pending, source, at)
            if total:
                current.notes.append(total)
        elif pending:
            if re.fullmatch(r"[\W_]{3,}", line):
                continue  # a separator line between steps
            if not _has_words(line) and max(len(t) for t in line.split()) >= 16:
                # a blob (base64, a hash dump); a short wrapped rest such as '1, 3.' or '4711-001' continues its step
                shown = line if len(line) <= 40 else line[:37] + "..."
                raise InputError(
                    f"this line has nothing of a step in it (no operation, part, tool or sentence): {shown!r}",
                    f"{source}:{lineno}",
                )
            ln, n, body, op = pending[-1]
            if re.match(r"^\d+\.\d+(?:\.\d+)*[.)]?\s+\S", line):
                shown = shortened(line, 60)
                current.notes.append(f"{at(lineno)} is a sub-step, read as part of step {n}: {shown!r}")
                # Its text joins the step's description (before the step's fields), its fields the step's fields.
                sub = FIELD.search(line)
                text, fields = (line[: sub.start()], line[sub.start():]) if sub else (line, "")
                text = text.strip()
                text = text if re.search(r"[.;:]$", text) else text + "."
                mark = FIELD.search(body)
                if mark:
                    body = body[: mark.start()].rstrip() + " " + text + " " + body[mark.start():].lstrip()
                else:
                    body = (body if re.search(r"[.;:]$", body) else body + ".") + " " + text
                if fields:
                    body = body if re.search(r"[.;:]$", body.rstrip()) else body.rstrip() + "."
                pending[-1] = (ln, n, (body + " " + fields).strip(), op)
                continue
            field = re.match(r"^(?:[-*\u2022\u2013]\s+)?(?=(?:tools?|parts?|time|duration|after|predecessors?)\s*:)", line,
                             re.IGNORECASE)
            if field:
                # A field on a line of its own ('   Tool: hand press', '- Time: 5 s'): it ends what comes before.
                line = line[field.end():]
                body = body if re.search(r"[.;:]$", body) else body + "."
            pending[-1] = (ln, n, body + " " + line, op)
        elif re.fullmatch(r"[\W_]{3,}", line):
            continue  # a separator line ('-----', '====')
        elif _broken_step(line):
            shown = line if len(line) <= 40 else line[:37] + "..."
            raise InputError(
                f"this line starts like a step but is not written as one: {shown!r} "
                "(expected a number, a '.', ')' or ':' and a space, e.g. '3. Fit cover: ...')",
                f"{source}:{lineno}",
            )
        elif _is_note(line):
            shown = shortened(line)
            current.notes.append(f"{at(lineno)} above the first step is read as a note, not a step: {shown!r}")
        else:
            raise InputError("expected a numbered step such as '1. Install O-ring: ...'", f"{source}:{lineno}")
    flush()
    if not products:
        first = next((i for i, ln in enumerate(lines, start=1) if ln.strip()), 1)
        raise InputError(f"no product named: {NAME_HINT}", f"{source}:{first}")
    return products


def _next_is_step(lines: list[str], lineno: int) -> bool:
    for raw in lines[lineno:]:
        if raw.strip():
            if _match(raw.strip()):
                return True
            if re.fullmatch(r"[\W_]{3,}", raw.strip()) or NOTE_LABEL.match(raw.strip()):
                continue  # a separator or a labelled note line ('Revision: C') may come between
            name = name_line(raw)
            if name is None or not name.family:  # a 'Product family:' line may come between
                return False
    return False


def _part_field(body: str) -> str:
    """The Part field(s) of a step's text, as _step reads them ('' when there is none)."""
    marks = list(FIELD.finditer(body))
    values = []
    for i, m in enumerate(marks):
        if m.group(1).lower().rstrip("s") == "part":
            end = marks[i + 1].start() if i + 1 < len(marks) else len(body)
            values.append(body[m.end():end].strip().rstrip(".").strip())
    return "; ".join(v.rstrip(";, ") for v in values)


def _step(number: int, body: str, line: int, source: str, code: str | None = None, counted: bool = False) -> Step:
    where = f"{source}:{line}"
    fields: dict[str, str] = {}
    marks = list(FIELD.finditer(body))
    head = body[: marks[0].start()] if marks else body
    for i, m in enumerate(marks):
        end = marks[i + 1].start() if i + 1 < len(marks) else len(body)
        key = m.group(1).lower().rstrip("s")
        key = {"duration": "time", "predecessor": "after"}.get(key, key)
        value = body[m.end():end].strip().rstrip(".").strip()
        if key in fields and key != "time":  # a sub-step's tools, parts and predecessors add to the step's
            value = fields[key].rstrip(";, ") + "; " + value
        elif key in fields:  # and its time too
            value = f"{(parse_time(fields[key], where) or 0) + (parse_time(value, where) or 0):g} s"
        fields[key] = value
    operation, _, description = head.partition(":")
    if not description:
        # "Fit base – fit the base plate.": a dash between two words also ends the operation.
        dash = re.search(r"\s+[-\u2013\u2014]+\s+", head)
        if dash and dash.start() > 0:
            operation, description = head[: dash.start()], head[dash.end():]
    operation = operation.strip().rstrip(".")
    description = description.strip()
    if not operation:
        raise InputError(f"step {number} has no operation", where)
    tools = [t for t in (x.strip().rstrip(".") for x in re.split(r"\s*(?:[,;]|\band\b)\s*", fields.get("tool", ""))) if t]
    parts = [parse_part(item, counted) for item in split_parts(fields.get("part", ""))]
    if "part" not in fields:
        # No Part field: the part IDs the description names are the step's parts ("push O-ring p169 along the
        # guide sleeve ...", cn11 step 7 of data_valve.txt), read as the prose reader reads them (name, count, role).
        # A Part field is the step's own list: an ID only its description names there is the work piece.
        parts = [u for u in _parts_and_tools(description, operation)[0] if u.part_number]
    duration = parse_time(fields["time"], where) if "time" in fields else None
    step = Step(
        index=number,
        operation=operation,
        description=description,
        op_type=classify(operation, description),
        duration=duration,
        tools=tools,
        parts=parts,
        op_code=code,
        line=line,
        text=f"{code[3:] if code else number}. {body}",
    )
    if "after" in fields:
        step.predecessors = [_int_ref(r, where) for r in parse_refs(fields["after"], where)]
    return step


def _total_note(line: str, lineno: int, pending: list, source: str, at=_line_at):
    """A 'Total: 245 s' line is no step; a total that is not the sum of the steps' times is noted."""
    m = TOTAL.match(line)
    try:
        total = parse_time(m.group(1), f"{source}:{lineno}")
        steps = [_step(n, body, ln, source) for ln, n, body, _ in pending]
    except InputError:
        return f"{at(lineno)} is read as a total, not a step: {line!r}"
    times = [st.duration for st in steps]
    if total is not None and times and None not in times and abs(sum(times) - total) > 0.5:
        return f"the total at {at(lineno)} says {total:g} s, but the steps' times add up to {sum(times):g} s"
    return None


def _codes_to_steps(product: Product, pending: list, source: str) -> None:
    """With operation codes, After names codes: map them to the steps' numbers (never a position)."""
    by_code: dict[int, int] = {}
    for step, (ln, n, _, _) in zip(product.steps, pending):
        if n in by_code:
            raise InputError(f"operation code {n} of {product.id} is given twice; each operation needs its own code",
                             f"{source}:{ln}")
        by_code[n] = step.index
    for step in product.steps:
        preds = []
        for ref in step.predecessors or []:
            if ref not in by_code:
                codes = ", ".join(str(c) for c in list(by_code)[:12])
                raise InputError(
                    f"step {step.index} of {product.id} comes after operation {ref}, which does not exist "
                    f"(After names operation codes; codes here: {codes})",
                    f"{source}:{step.line}",
                )
            preds.append(by_code[ref])
        if step.predecessors is not None:
            step.predecessors = preds


def _int_ref(ref: str, where: str) -> int:
    if not ref.isdigit():
        raise InputError(f"predecessor {ref!r} is not a step number", where)
    return int(ref)


def _resolve_order(product: Product, source: str) -> None:
    seen = set()
    for step in product.steps:
        if step.index in seen:
            raise InputError(f"step {step.index} of {product.id} is numbered twice", f"{source}:{step.line}")
        seen.add(step.index)
