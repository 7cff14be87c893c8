"""Rows to steps, for the layouts that keep steps in a table (Markdown, CSV/TSV, and the office readers' grids).

Header names vary between factories. A header is compared with the synonym table `ALIASES`
after normalising it (lower case; a time unit such as "(min)", "[s]", "/s", ", min" or "in min"
taken out and kept; "(s)" plurals, other parenthesised qualifiers and punctuation dropped; every
word singular), so "Tool(s)", "TOOLS", "Preceding ops", "Std. time (min)" and "Cycle time/s"
are found. Keys: step, op, operation, description, tools, parts, qty, part_name, time, after,
before (successors), product, kind. A header that matches no alias but has a predecessor word
(pred..., preced..., depend..., prereq..., previous, prior) is the After column, so a
predecessor column is never dropped: its values are read, and an unreadable one is an error
with its line. Every other column that is not read (unknown, or a second column of one key)
becomes a warning on the table's products (Product.notes: `kb ingest` and `kb validate` show
it). A time unit in the header applies to bare numbers ("Time (min)" 1.5 is 90 s).

A step's operation may be written as "Operation: description" or "Op 10 Operation" in one
cell. Whether a step column (Seq, No., Step) holds step numbers or operation codes is decided
from the data (common.numbers_are_codes): 10, 20, 30 or 010, 020 are codes, and the steps are
numbered by position, as in the numbered layout. Predecessors refer to op codes when the table
has codes (a code given twice, or an After value that is no code, is an error: never a row
position), else to step numbers. A Total/Sum row is no step (a total that disagrees with the
steps' times is noted); blank rows are skipped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product, Step
from assemplanner.knowledge.optypes import classify
from assemplanner.knowledge.readers.common import (
    NOTE_LABEL,
    counts_before_units,
    normalize_op_code,
    numbers_are_codes,
    parse_part,
    parse_refs,
    parse_time,
    shortened,
    split_list,
)
from assemplanner.knowledge.readers.naming import clean_kind, family_kind, product_key, split_name

# The synonym table: each column key and the header names plants give it. Headers are compared
# after `_normal` (lower case, units and '(s)' dropped, punctuation to spaces, each word singular),
# so "Tool(s)", "TOOLS" and "tools:" are one name, and "Preceding ops" is "preceding op".
ALIASES = {
    "step": ("step", "step no", "step nr", "step #", "step number", "no", "nr", "num", "number", "#", "seq", "seq no",
             "seq nr", "sequence", "sequence no", "sequence number", "index", "pos", "position", "s no", "sl no",
             "sr no", "serial no", "line no"),
    "op": ("op", "op code", "op no", "op nr", "op #", "op number", "op id", "operation no", "operation nr",
           "operation #", "operation number", "operation code", "operation id", "opcode", "opn", "opn no", "oper no",
           "work step no"),
    "operation": ("operation", "operation name", "op name", "task", "task name", "activity", "name", "work element",
                  "process", "process step", "step name", "work step", "action", "job", "operation title"),
    "description": ("description", "detail", "instruction", "work instruction", "remark", "note", "desc",
                    "work content", "work description", "content", "step description", "operation description",
                    "task description", "explanation", "method", "comment", "what to do", "instruction text"),
    "tools": ("tool", "equipment", "tooling", "resource", "fixture", "jig", "device", "aid", "tool equipment",
              "tool and equipment", "tool no", "tool id", "tool used", "equipment used", "machine"),
    "parts": ("part", "material", "component", "part list", "bom", "part no", "part number", "part used",
              "material used", "component used", "item used", "material no"),
    "time": ("time", "duration", "cycle time", "process time", "std time", "standard time", "task time", "second",
             "sec", "work time", "op time", "operation time", "processing time", "time per unit", "time per piece",
             "labour time", "labor time", "execution time", "minute", "min", "std min", "standard minute", "t",
             "t e", "te"),
    "after": ("after", "predecessor", "preceded by", "preceding", "preceding op", "preceding operation",
              "preceding step", "predecessor op", "predecessor step", "pred", "depends on", "depend on",
              "dependency", "prerequisite", "prerequisite op", "follow", "prev", "previous", "previous op",
              "previous step", "previous operation", "prior", "prior op", "prior step", "after op", "after step",
              "requires", "required op", "precedence", "must follow", "follows op", "follows step"),
    "before": ("before", "successor", "successor op", "successor step", "next", "next op", "next step",
               "next operation", "followed by", "precede", "precedes", "before op", "before step"),
    "qty": ("qty", "quantity", "pcs", "pc", "no of pcs", "no of part", "amount", "qty pc", "part qty", "qnty"),
    "part_name": ("part name", "part description", "material description", "component name", "component description",
                  "item description", "designation", "part designation"),
    "product": ("product", "product id", "model", "assembly", "article", "product no", "product code",
                "product number", "product name", "model no", "article no", "assembly no"),
    "kind": ("type", "product type", "family", "kind", "product family", "product kind", "product group",
             "category", "product category"),
}
# What a header that matches no alias is read as when one of its words says so (a header such as
# "Predecessor ops (codes)" or "Depends on op no."): a predecessor column is never dropped silently.
_KEY_WORDS = {
    "after": re.compile(r"^(?:pred|preced|depend|prereq|previous|prior)", re.IGNORECASE),
    "before": re.compile(r"^(?:successor|succeed)", re.IGNORECASE),
}
# A time unit written with the header: "Time (min)", "Time [s]", "Cycle time/s", "Std. time, min", "Time in min".
_UNIT_WORD = r"(?:s|sec|secs|seconds?|min|mins|minutes?|h|hrs?|hours?)"
_UNIT = re.compile(
    rf"\s*(?:[(\[]\s*(?:in\s+)?(?P<a>{_UNIT_WORD})\.?\s*[)\]]|/\s*(?P<b>{_UNIT_WORD})\.?$|,\s*(?P<c>{_UNIT_WORD})\.?$|"
    rf"\s+in\s+(?P<d>{_UNIT_WORD})\.?$)",
    re.IGNORECASE,
)
_UNIT_HEADERS = {"second": "s", "sec": "s", "minute": "min", "min": "min", "std min": "min", "standard minute": "min"}


def _singular(word: str) -> str:
    if len(word) >= 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


def _normal(header: str) -> tuple[str, Optional[str]]:
    """(header as compared with the aliases, the time unit it names or None)."""
    h = " ".join(header.strip().lower().split())
    unit = None
    m = _UNIT.search(h)
    if m:
        unit = next(g for g in m.groups() if g)
        h = h[: m.start()] + " " + h[m.end():]
    h = re.sub(r"\((?:s|es)\)", "", h)  # "Tool(s)"
    h = re.sub(r"\([^()]*\)|\[[^\[\]]*\]", " ", h)  # "Predecessors (op no.)": a qualifier
    h = re.sub(r"[^\w#]+", " ", h).strip()
    h = " ".join(_singular(w) for w in h.split())
    if unit:
        unit = "min" if unit.startswith("m") else "h" if unit.startswith("h") else "s"
    return h, unit


_ALIAS_KEYS = {_normal(name)[0]: key for key, names in ALIASES.items() for name in names}


def column_key(header: str) -> Optional[str]:
    """The column key a header names (ALIASES), or None."""
    h, _ = _normal(header)
    if not h:
        return None
    if h in _ALIAS_KEYS:
        return _ALIAS_KEYS[h]
    for key, pattern in _KEY_WORDS.items():
        if any(pattern.match(w) for w in h.split()):
            return key
    return None


@dataclass
class Header:
    """A step table's header row: which column is read as what, and what is not read."""

    names: list[str]
    mapping: dict[int, str]  # column index -> key
    units: dict[str, str] = field(default_factory=dict)  # key -> time unit of the header ("min")
    where: str = ""

    def cells(self, record: list[str]) -> dict[str, str]:
        """A row's cells by key; a bare number under 'Time (min)' gets its unit."""
        out = {}
        for k, key in self.mapping.items():
            value = record[k] if k < len(record) else ""
            unit = self.units.get(key)
            if unit and unit != "s" and re.fullmatch(r"\s*\d+(?:[.,]\d+)?\s*", value):
                value = f"{value.strip()} {unit}"
            out[key] = value
        return out

    def notes(self, records: list[list[str]]) -> list[str]:
        """Warnings for the columns that are not read (issue 12: never drop a column silently)."""
        out = []
        first: dict[str, int] = {k: i for i, k in sorted(self.mapping.items(), reverse=True)}
        for i, name in enumerate(self.names):
            if i in self.mapping:
                continue
            label = " ".join(name.split())
            filled = sum(1 for r in records if i < len(r) and r[i].strip())
            if not label and not filled:
                continue
            what = f"column {i + 1}" + (f" {label!r}" if label else " (no header)")
            held = f" ({filled} {'cell' if filled == 1 else 'cells'} with values)" if filled else ""
            key = column_key(name) if label else None
            if key is not None:
                other = " ".join(self.names[first[key]].split())
                out.append(f"{what} of the step table at {self.where} is not read: {other!r} is already the {key} "
                           f"column{held}")
            else:
                out.append(f"{what} of the step table at {self.where} is not read: no column the reader knows"
                           f"{held}; rename it (e.g. Operation, Description, Tools, Parts, Time, After) to have it read")
        return out


@dataclass
class Row:
    """One step row: its cells by column key, and where it is (a line, or a sheet cell / page for office files)."""

    line: Optional[int]
    cells: dict[str, str] = field(default_factory=dict)
    location: Optional[str] = None  # "HC2!A5", "page 2", "table 1 row 3"; None: the line says where
    cell_locations: dict[str, str] = field(default_factory=dict)  # column key -> "HC2!F5"

    def at(self, source: str, key: Optional[str] = None) -> str:
        where = self.cell_locations.get(key or "") or self.location or self.line
        return f"{source}:{where}" if where else source


@dataclass
class Context:
    """What the document says about the product of a table, above it: a heading, a title, a family line."""

    id: Optional[str] = None
    kind: Optional[str] = None
    title: Optional[str] = None
    line: Optional[int] = None
    location: Optional[str] = None
    notes: list[str] = field(default_factory=list)
    origin: str = "document"  # "file": only the file name names it


NAME_HINT = (
    "name the product above the table (a heading such as '# Ball valve bv40', or a line 'Product: bv40') "
    "or in a Product column"
)
_SHEET_HINT = (
    "name the product in a row above the header (a title such as 'Ball valve bv40', or 'Product: bv40'), "
    "in a Product column, or name the sheet after it"
)


def read_header(headers: list[str], where: str) -> Header:
    """The header row of a step table; no operation (or description) column is an error at `where`."""
    mapping = header_keys(headers)
    if "operation" not in mapping.values() and "description" not in mapping.values():
        raise InputError(
            f"the table has no operation column (headers: {', '.join(h.strip() for h in headers)}); "
            "expected e.g. 'Operation' or 'Task'",
            where,
        )
    units = {}
    for i, key in mapping.items():
        unit = _normal(headers[i])[1] or _UNIT_HEADERS.get(_normal(headers[i])[0])
        if key == "time" and unit:
            units[key] = unit
    return Header(list(headers), mapping, units, where)


def map_header(headers: list[str], where: str) -> dict[int, str]:
    return read_header(headers, where).mapping


def header_keys(headers: list[str]) -> dict[int, str]:
    mapping: dict[int, str] = {}
    for i, h in enumerate(headers):
        key = column_key(h)
        if key and key not in mapping.values():
            mapping[i] = key
    return mapping


def is_header(cells: list[str]) -> bool:
    """A row that heads a step table: an operation (or description) column and at least one other known column."""
    keys = set(header_keys(cells).values())
    return bool(keys & {"operation", "description"}) and len(keys) >= 2


# "Op 10 Fit relay", "OP20: Wire", "Operation 30 - Test" in an operation cell of a table with no op column.
_OP_IN_CELL = re.compile(r"^(?:op|operation)\.?\s*(\d+)\s*(?:[:.)\-–—]\s*|\s+)(?P<rest>\S.*)$", re.IGNORECASE)


def rows_to_steps(rows: list[Row], source: str, product_id: str) -> list[Step]:
    """Steps of one product's rows, numbered by the step column, else by position.

    Whether a step (Seq, No.) column holds step numbers or operation codes is decided from the
    data, as for the numbered layout: 10, 20, 30 (or 010, 020) are operation codes, and then the
    steps are numbered by position (1, 2, 3) and After names the codes; 1, 2, 3 are step numbers.
    """
    steps: list[Step] = []
    in_cell = {}
    if not any(r.cells.get("op", "").strip() for r in rows):
        for position, row in enumerate(rows, start=1):
            m = _OP_IN_CELL.match(row.cells.get("operation", "").strip())
            if m:
                in_cell[position] = (m.group(1), m.group("rest"))
    numbers = [r.cells.get("step", "").strip().rstrip(".") for r in rows]
    named_codes = all(n and re.fullmatch(r"(?:op|operation)\.?\s*\d+", n, re.IGNORECASE) for n in numbers)  # "Op 10"
    step_codes = (not in_cell and not any(r.cells.get("op", "").strip() for r in rows)
                  and (numbers_are_codes(numbers) or named_codes))
    has_op = bool(in_cell) or step_codes or any(r.cells.get("op", "").strip() for r in rows)
    # '1 bar clamp block p6074' where every other part has a count: one bar clamp block (common.counts_before_units).
    counted = not any(r.cells.get("qty", "").strip() for r in rows) and counts_before_units(
        [item for r in rows for item in split_list(r.cells.get("parts", ""))])
    refs: list[tuple[Step, list[str], Row, str]] = []
    by_code: dict[str, Step] = {}
    code_row: dict[str, Row] = {}
    for position, row in enumerate(rows, start=1):
        c = row.cells
        operation = c.get("operation", "").strip()
        description = c.get("description", "").strip()
        raw_code = c.get("op", "")
        if position in in_cell:
            raw_code, operation = in_cell[position]
        if not operation and description:
            operation, _, description = description.partition(":")
        elif ":" in operation and not description:
            operation, _, description = operation.partition(":")
        operation, description = operation.strip().rstrip("."), description.strip()
        if not operation:
            raise InputError(f"step {position} of {product_id} has no operation", row.at(source, "operation"))
        index = position
        if step_codes:
            raw_code = c["step"]
        elif c.get("step", "").strip():
            raw = c["step"].strip().rstrip(".")
            if not raw.isdigit():
                raise InputError(f"step number {raw!r} is not a whole number", row.at(source, "step"))
            index = int(raw)
        code = normalize_op_code(raw_code)
        step = Step(
            index=index,
            operation=operation,
            description=description,
            op_code=code,
            op_type=classify(operation, description),
            duration=parse_time(c.get("time", ""), row.at(source, "time")),
            tools=split_list(c.get("tools", "")),
            parts=_parts(c, row, source, counted),
            line=row.line,
            location=row.location,
            text=" | ".join(v for v in c.values() if v),
        )
        if code:
            key = _code_key(code)
            if key in by_code:
                first = code_row[key]
                column = "step" if step_codes else "op"
                raise InputError(
                    f"operation code {code} of {product_id} is given twice (first at {first.at(source).rsplit(':', 1)[-1]}); "
                    "each operation needs its own code",
                    row.at(source, column),
                )
            by_code[key], code_row[key] = step, row
        steps.append(step)
        for key in ("after", "before"):
            if c.get(key, "").strip():
                refs.append((step, c[key], row, key))
    by_index = {str(s.index): s for s in steps}
    by_name: dict[str, list[Step]] = {}
    for s_ in steps:
        by_name.setdefault(" ".join(s_.operation.casefold().split()), []).append(s_)
    preds: dict[int, list[int]] = {}
    for step, cell, row, key in refs:
        named = _refs_by_name(cell, by_name)
        items = [] if named is not None else parse_refs(cell, row.at(source, key))
        for target in named or []:
            if key == "after":
                preds.setdefault(step.index, []).append(target.index)
            else:
                preds.setdefault(target.index, []).append(step.index)
        for ref in items:
            if has_op:
                # In a table with operation codes, After names codes: never a row position.
                target = by_code.get(_code_key(normalize_op_code(ref) or ref))
                if target is None:
                    relation = "comes after" if key == "after" else "comes before"
                    raise InputError(
                        f"step {step.index} of {product_id} {relation} operation {ref}, which does not exist "
                        f"({'After' if key == 'after' else 'Before'} names operation codes; codes here: {_codes(by_code)})",
                        row.at(source, key),
                    )
            elif ref in by_index:
                target = by_index[ref]
            else:
                relation = "comes after" if key == "after" else "comes before"
                raise InputError(f"step {step.index} of {product_id} {relation} step {ref}, which does not exist",
                                 row.at(source, key))
            if key == "after":
                preds.setdefault(step.index, []).append(target.index)
            else:
                preds.setdefault(target.index, []).append(step.index)
    for step in steps:
        if step.index in preds:
            step.predecessors = list(dict.fromkeys(preds[step.index]))
    return steps


def _refs_by_name(cell: str, by_name: dict[str, list[Step]]) -> Optional[list[Step]]:
    """Predecessors named by their operation ('Fit cartridge; Screw bonnet nut'), each naming one step; else None."""
    items = [" ".join(i.casefold().split()).rstrip(".") for i in split_list(cell)]
    if not items or not all(len(by_name.get(i, [])) == 1 for i in items):
        return None
    if all(re.fullmatch(r"(?:op|operation|step|no\.?|#)?\s*[\w.-]+", i) and any(ch.isdigit() for ch in i) for i in items):
        return None  # '10', 'op 20': codes and numbers are read as such
    return [by_name[i][0] for i in items]


def _parts(c: dict[str, str], row: Row, source: str, counted: bool = False) -> list:
    """The step's parts; a Qty column and a Part name column beside a Part no. column go with its items."""
    items = split_list(c.get("parts", ""))
    parts = [parse_part(item, counted) for item in items]
    for key in ("qty", "part_name"):
        values = split_list(c.get(key, "")) if c.get(key, "").strip() else []
        if not values:
            continue
        if not parts and key == "part_name":
            parts = [parse_part(v) for v in values]
            continue
        if len(values) != len(parts):
            what = "quantities" if key == "qty" else "part names"
            raise InputError(f"{len(values)} {what} for {len(parts)} parts (give one per part, separated by ';')",
                             row.at(source, key))
        for part, value in zip(parts, values):
            if key == "qty":
                m = re.fullmatch(r"(\d+(?:[.,]\d+)?)\s*(?:x|×|pcs?\.?)?", value.strip(), re.IGNORECASE)
                if not m:
                    raise InputError(f"cannot read the quantity {value!r} (expected a number such as '2')",
                                     row.at(source, key))
                part.quantity = part.quantity if part.quantity is not None else float(m.group(1).replace(",", "."))
            elif part.part_number and part.name == part.part_number:
                part.name = value
            elif part.part_number is None and len(part.name.split()) == 1 and any(ch.isdigit() for ch in part.name):
                part.part_number, part.name = part.name, value  # 'Part no.' 4711-001 beside 'Part name' housing
    return parts


def _code_key(code: str) -> str:
    return code.strip().casefold()


def _codes(by_code: dict[str, Step]) -> str:
    codes = [s.op_code.split()[-1] if s.op_code.startswith("op ") else s.op_code for s in by_code.values() if s.op_code]
    return ", ".join(codes[:12]) + (" ..." if len(codes) > 12 else "")


# A row that sums the steps up ("Total", "Sum", "Total time:", "Σ"): no step.
_TOTAL = re.compile(
    r"^(?:grand\s+|sub-?\s*)?(?:total|sum|summe|gesamt|σ|∑)(?:\s+(?:time|work\s+content|cycle\s+time|duration|"
    r"seconds?|s|min))?(?:\s*\([^()]*\))?\s*[:=]?$",
    re.IGNORECASE,
)


def is_total_row(cells: list[str]) -> bool:
    """A row of a grid whose first filled cell says 'Total' (or 'Sum', 'Σ')."""
    first = next((c for c in cells if c and c.strip()), "")
    return bool(_TOTAL.match(re.sub(r"[*_`]+", "", first).strip()))


def split_totals(rows: list[Row], source: str) -> tuple[list[Row], list[str]]:
    """(the step rows, notes): a Total row is no step; a total that is not the sum of the times is noted."""
    steps, totals = [], []
    for row in rows:
        labels = [re.sub(r"[*_`]+", "", row.cells.get(k, "")).strip() for k in ("step", "op", "operation", "description", "product")]
        if any(_TOTAL.match(v) for v in labels if v):
            totals.append(row)
        else:
            steps.append(row)
    notes = []
    for row in totals:
        where = row.at(source).rsplit("/", 1)[-1]
        try:
            total = parse_time(row.cells.get("time", ""), where)
        except InputError:
            total = None
        times = []
        for r in steps:
            try:
                times.append(parse_time(r.cells.get("time", ""), where))
            except InputError:
                times.append(None)
        if total is not None and None not in times and abs(sum(times) - total) > 0.5:
            notes.append(f"the Total row at {where} says {total:g} s, but the steps' times add up to {sum(times):g} s")
    return steps, notes


def group_products(
    rows: list[Row], source: str, context: Optional[Context], where: str, notes: Optional[list[str]] = None
) -> list[Product]:
    """Split rows by their product column (or give them the product named above the table), in first-seen order.

    A product cell is split into kind and ID like a heading ('ball valve bv40' -> ball valve, bv40), and
    IDs compare case-insensitively, so 'bv40', 'BV40' and 'ball valve bv40' rows are one product.
    `where` is the table's header, for the error when nothing names a product; `notes` (columns
    not read, a Total row that disagrees) go to every product of the table. A Total row is no step.
    """
    context = context or Context()
    rows, total_notes = split_totals(rows, source)
    table_notes = list(notes or []) + total_notes
    if not rows:
        raise InputError("the step table has only a Total row, no steps", where)
    default_key = product_key(context.id) if context.id else None
    groups: dict[str, list[Row]] = {}
    ids: dict[str, str] = {}
    kinds: dict[str, str] = {}
    for row in rows:
        cell = row.cells.get("product", "").strip()
        if cell:
            kind, pid = split_name(cell)
        elif context.id:
            kind, pid = None, context.id
        else:
            hint = _SHEET_HINT if source.lower().endswith((".xlsx", ".xlsm")) else NAME_HINT
            raise InputError(f"no product for this step row: {hint}", row.at(source))
        key = product_key(pid)
        groups.setdefault(key, []).append(row)
        # The ID as the document writes it: a heading's spelling over the column's, the column's over a file name's
        # ('pgr5-routing.csv' with 'PGR5' in the product column is PGR5).
        ids.setdefault(key, context.id if key == default_key and context.origin != "file" else pid)
        if row.cells.get("kind", "").strip():
            kinds.setdefault(key, clean_kind(row.cells["kind"]) or "product")
        elif kind:
            kinds.setdefault(key, kind)
    products = []
    unnamed_heading = context.id and default_key not in groups and context.origin != "file"
    for key, prow in groups.items():
        pid = ids[key]
        is_default = key == default_key
        # The context's notes are its product's; a context that names no product (only notes above the table) and a
        # file name that names none of the table's products give theirs to every product of the table.
        shared = context.id is None or (context.origin == "file" and default_key not in groups)
        notes = (list(context.notes) if is_default or shared else []) + table_notes
        if unnamed_heading and len(groups) == 1:
            notes.append(
                f"the heading {context.title or context.id!r} names {context.id}, but the product column names {pid}; "
                f"read as product {pid}"
            )
        kind = kinds.get(key) or (context.kind if is_default or len(groups) == 1 and unnamed_heading else None)
        products.append(
            Product(
                id=pid,
                kind=kind or "product",
                title=context.title if is_default else None,
                steps=rows_to_steps(prow, source, pid),
                line=context.line if is_default and context.line else prow[0].line,
                location=context.location if is_default and context.location else prow[0].location,
                notes=notes,
            )
        )
    return products


class Namer:
    """Follows the lines above step tables and says which product each table holds (issue 12 §1).

    A strong name (a heading, 'Product: HC2', 'Assembly process for ...') holds until the next
    one; a weak one (a plain title line such as 'Hydraulic cylinder HC2') counts only for the
    next table and only while no other text comes between (except when it opens the document);
    a 'Product family:' line gives the next table's product its kind when its name gives none
    (naming.family_kind: a name's own kind wins, and a family naming another kind is noted). Without any of these the
    file name can name the product ('bv40.md', 'ball_valve_bv40.xlsx').
    """

    def __init__(self, source: str, file_default: bool = True, keep_notes: bool = False, unnamed_notes: bool = False):
        self.source = source
        # unnamed_notes (the CSV reader): such a line is a note also where no line above names the product (the
        # product column or the file name does): the few lines above a routing sheet's header are its preamble.
        self.unnamed_notes = unnamed_notes
        # keep_notes (the workbook and Markdown readers): a row or line between the product's name and its table that
        # names nothing ('Note: flush the rig first.', 'Revision B. Terminal cover for ...') is kept as a note of the
        # product, as the numbered reader keeps such a line: never dropped unsaid.
        self.keep_notes = keep_notes
        self.pending_notes: list[str] = []
        self.pending_texts: list[str] = []  # the lines of pending_notes, as the Namer read them
        self.strong: Optional[Context] = None
        self.strong_heading = False
        self.used = True
        self.weak: Optional[Context] = None
        self.family: Optional[str] = None
        self.seen_text = False
        self.fallback: Optional[Context] = None
        if file_default:
            from assemplanner.knowledge.readers.naming import name_from_file

            named = name_from_file(source)
            if named:
                self.fallback = Context(id=named[1], kind=named[0], origin="file")

    def line(self, text: str, line: Optional[int] = None, location: Optional[str] = None, heading: bool = False,
             note_location: Optional[str] = None, as_written: Optional[str] = None, note_at: Optional[str] = None) -> None:
        from assemplanner.knowledge.readers.naming import is_label, name_line

        if not text.strip():
            return
        name = name_line(text, heading=heading)
        if name is None:
            self.seen_text = True
            self._unread_id(text, line, location)
            named = (self.strong is not None and not self.used) or self.weak is not None or self.unnamed_notes
            # A section title is no note, nor a bare label that names the document ('ROUTING SHEET', 'Work instruction').
            if self.keep_notes and named and not heading and not text.lstrip().startswith("#") and not is_label(text):
                shown = shortened(" ".join((as_written or text).split()))  # the line as written, its commas kept
                where = note_at or (f"cell {note_location or location}" if (note_location or location)
                                    else (f"line {line}" if line else "a line"))
                self.pending_notes.append(f"{where} above the first step is read as a note, not a step: {shown!r}")
                self.pending_texts.append(" ".join(text.split()))
            if self.weak is not None and not self.weak_opens and not (self.keep_notes and NOTE_LABEL.match(text.strip())):
                self.weak = None  # (a labelled note between a title row and its table keeps the title, as in numbered)
            return
        if name.family:
            self.family = name.kind
            self.family_at = str(location) if location else f"line {line}" if line else ""
            return
        ctx = Context(id=name.id, kind=name.kind, title=name.title, line=line, location=location, notes=list(name.notes))
        if not name.strong:
            self.weak, self.weak_opens = ctx, not self.seen_text
            self.seen_text = True
            return
        is_heading = heading or text.lstrip().startswith("#")
        if self.strong is not None and not self.used:
            if product_key(self.strong.id) == product_key(ctx.id):
                self.strong.kind = self.strong.kind or ctx.kind
                return
            if is_heading == self.strong_heading:
                raise InputError(f"product {self.strong.id} has no step table", self._at(self.strong))
            ctx.notes.append(
                f"{self.strong.title!r} ({self._at(self.strong).rsplit(':', 1)[-1]}) names {self.strong.id} and "
                f"{ctx.title!r} names {ctx.id} for one table; read as product {ctx.id}"
            )
        self.strong, self.strong_heading, self.used = ctx, is_heading, False
        self.weak = None
        self.seen_text = True

    weak_opens = False
    family_at = ""  # where the last 'Product family:' line is ('line 3', "Routing!A2")
    unread: Optional[tuple[str, str, str]] = None  # (line, where, ID token) of a line with an ID not read as a name

    def _unread_id(self, text: str, line: Optional[int], location: Optional[str]) -> None:
        from assemplanner.knowledge.readers.naming import _TOKEN, _strip_decoration, is_id_token

        bare = _strip_decoration(re.sub(r"^#+\s*|[*`]+", "", text.strip()))
        if self.unread is None and len(bare.split()) <= 12:
            token = next((t.group(0) for t in _TOKEN.finditer(bare) if is_id_token(t.group(0))), None)
            if token:
                self.unread = (" ".join(text.split()), str(location or f"line {line}" if (location or line) else ""), token)

    def table(self) -> Optional[Context]:
        """The product context of the table that starts here."""
        if self.strong is not None and not self.used:
            ctx = self.strong
        elif self.weak is not None:
            ctx = self.weak
        elif self.strong is not None:
            ctx = self.strong
        else:
            ctx = self.fallback
            if ctx is not None and self.unread is not None:
                # Two readings: a line above the table holds an ID, but the file name named the product.
                text, where, token = self.unread
                # That note says what the line is; it is not noted twice.
                kept = [(n, t) for n, t in zip(self.pending_notes, self.pending_texts) if t != text]
                self.pending_notes, self.pending_texts = [n for n, _ in kept], [t for _, t in kept]
                ctx = Context(**{**ctx.__dict__, "notes": list(ctx.notes) + [
                    f"{text!r} ({where}) holds {token} but was not read as the product's name; "
                    f"the file name names product {ctx.id}"]})
        self.unread = None
        if ctx is not None and self.family:
            # A name's own kind wins over the family line's; a family that names another kind is noted (issue 12 §1).
            # Only the file name naming the product: the family line gives the kind, as it always did.
            kind, notes = (self.family, []) if ctx.origin == "file" else family_kind(ctx.kind, self.family, ctx.title,
                                                                                      self.family_at)
            ctx = Context(**{**ctx.__dict__, "kind": kind, "notes": list(ctx.notes) + notes})
        if ctx is None and self.pending_notes:
            ctx = Context(notes=[])  # no line names the product: the notes go to the table's products
        if ctx is not None and self.pending_notes:
            ctx = Context(**{**ctx.__dict__, "notes": list(ctx.notes) + self.pending_notes})
        self.pending_notes, self.pending_texts = [], []
        self.used = True
        self.weak = None
        self.family = None
        self.seen_text = True
        return ctx

    def finish(self) -> None:
        if self.strong is not None and not self.used:
            raise InputError(f"product {self.strong.id} has no step table", self._at(self.strong))

    def _at(self, ctx: Context) -> str:
        where = ctx.location or ctx.line
        return f"{self.source}:{where}" if where else self.source


# ---------------------------------------------------------------------------- grids (office tables)

# Cells that list items: a line break inside such a cell separates items like ';' does.
_LIST_KEYS = {"tools", "parts", "after", "before", "qty", "part_name"}
# Columns a merged cell (or a cell left empty under a filled one in a PDF) spans down.
_SPAN_KEYS = {"product", "kind"}


@dataclass
class Grid:
    """A table as an office document holds it: rows of cell texts and where each cell is."""

    cells: list[list[str]]
    locate: "object"  # (row index, column index) -> location string, e.g. "HC2!B5", "page 2 table 1 row 3"
    row_location: "object" = None  # row index -> location of the row (defaults to its first cell)
    wrapped: bool = False  # line breaks in cells are wrapping (PDF), not breaks the writer typed


def grid_products(blocks: list, source: str, namer: Namer) -> list[Product]:
    """Products of a sequence of blocks: ('line', text, location, heading) and ('grid', Grid).

    A grid may hold several step tables, each under its own header row; rows above a header
    (a title, 'Product: HC2', 'Product family: ...') name that table's product.
    """
    from assemplanner.knowledge.readers.naming import name_line

    products: list[Product] = []
    for block in blocks:
        if block[0] == "line":
            _, text, location, heading = block
            namer.line(text, location=location, heading=heading, note_at=location)  # 'paragraph 2', 'page 1 line 3'
            continue
        grid: Grid = block[1]
        rows = grid.cells
        headers = [r for r, cells in enumerate(rows) if is_header(cells)]
        if not headers:
            for r, cells in enumerate(rows):
                namer.line(_joined(cells), location=grid.locate(r, 0))
            continue
        for r in range(headers[0]):
            namer.line(_joined(rows[r]), location=grid.locate(r, 0), note_location=grid.locate(r, _first_filled(rows[r])))
        for n, h in enumerate(headers):
            end = headers[n + 1] if n + 1 < len(headers) else len(rows)
            body = list(range(h + 1, end))
            # Rows after the last gap that only name something belong to the next table.
            preamble: list[int] = []
            if n + 1 < len(headers):
                gaps = [r for r in body if not any(c.strip() for c in rows[r])]
                if gaps:
                    tail = [r for r in body if r > gaps[-1]]
                    if tail and all(len({c for c in rows[r] if c.strip()}) <= 2 for r in tail) and any(
                        name_line(_joined(rows[r])) for r in tail
                    ):
                        preamble = tail
                        body = [r for r in body if r < gaps[-1]]
            header = read_header(rows[h], f"{source}:{grid.locate(h, 0)}")
            mapping = header.mapping
            step_rows: list[Row] = []
            spans: dict[str, str] = {}
            for r in body:
                cells = rows[r]
                if not any(c.strip() for c in cells):
                    continue
                values: dict[str, str] = {}
                for key, value in header.cells(cells).items():
                    value = value.strip()
                    if key in _LIST_KEYS and "\n" in value and ";" not in value and not grid.wrapped:
                        value = ";".join(value.splitlines())
                    value = " ".join(value.split())
                    if key in _SPAN_KEYS:
                        value = value or spans.get(key, "")
                        spans[key] = value
                    values[key] = value
                first = next((k for k, c in enumerate(cells) if c.strip()), 0)
                where = grid.row_location(r) if grid.row_location else grid.locate(r, first)
                step_rows.append(
                    Row(None, values, location=where, cell_locations={key: grid.locate(r, k) for k, key in mapping.items()})
                )
            if not step_rows:
                raise InputError("the step table has a header but no rows", f"{source}:{grid.locate(h, 0)}")
            header.where = grid.locate(h, 0)
            products += group_products(step_rows, source, namer.table(), f"{source}:{grid.locate(h, 0)}",
                                       header.notes([rows[r] for r in body]))
            for r in preamble:
                namer.line(_joined(rows[r]), location=grid.locate(r, 0), note_location=grid.locate(r, _first_filled(rows[r])))
    namer.finish()
    return products


def _joined(cells: list[str]) -> str:
    """A row above a table as one line: 'Product:' | 'HC2' -> 'Product: HC2'; a merged title once."""
    out: list[str] = []
    for c in cells:
        c = " ".join(c.split())
        if c and (not out or out[-1] != c):
            out.append(c)
    return row_line(out)


def row_line(cells: list[str]) -> str:
    """The filled cells of a row above a step table as one line for the Namer.

    A first cell that is a label by itself and a second that is its value ('Routing sheet' | 'Ball valve
    BV40', 'Product' | 'HC2', 'Product family' | 'hydraulic cylinders') read as 'label: value', as the
    label written with its colon would: the label is no part of the product's kind. Other cells
    ('Ball valve' | 'BV40', 'Routing sheet RS-311' | 'clean room line 2') are one line, joined by spaces.
    """
    from assemplanner.knowledge.readers.naming import is_label

    cells = [" ".join(c.split()) for c in cells if c and c.strip()]
    if len(cells) >= 2 and is_label(cells[0]) and not re.search(r"[:\uff1a]$", cells[0]):
        return f"{cells[0]}: {' '.join(cells[1:])}"
    return " ".join(cells)


def _first_filled(cells: list[str]) -> int:
    """The column of a row's first filled cell (0 for an empty row)."""
    return next((k for k, c in enumerate(cells) if c.strip()), 0)
