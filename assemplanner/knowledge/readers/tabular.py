"""Rows to steps, for the layouts that keep steps in a table (Markdown work instructions, CSV/TSV routing sheets).

Header names vary between factories; each column is recognised by the first alias it matches
(case-insensitive, punctuation and units ignored):

| column       | aliases                                                                          |
|--------------|----------------------------------------------------------------------------------|
| step         | step, no, nr, #, seq, sequence, index                                            |
| op           | op, op code, op no, operation no, operation code, opcode                          |
| operation    | operation, operation name, task, activity, name, work element                     |
| description  | description, details, instruction(s), work instruction, remarks, notes            |
| tools        | tool(s), equipment, tooling/tools, resource(s)                                    |
| parts        | part(s), material(s), component(s), part list, bom                                |
| time         | time, duration, time (s), duration (s), cycle time, process time, std time       |
| after        | after, predecessor(s), preceded by, depends on, prerequisites, follows           |
| product      | product, product id, model, assembly, article                                     |
| kind         | type, product type, family, kind                                                  |

A step's operation may be written as "Operation: description" in one cell. Predecessors refer
to op codes when the table has an op column, else to step numbers.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product, Step
from assemplanner.knowledge.optypes import classify
from assemplanner.knowledge.readers.common import normalize_op_code, parse_part, parse_refs, parse_time, split_list

ALIASES = {
    "step": ("step", "step no", "no", "nr", "num", "number", "#", "seq", "sequence", "index", "step number"),
    "op": ("op", "op code", "op no", "op nr", "operation no", "operation number", "operation code", "opcode", "op number"),
    "operation": ("operation", "operation name", "task", "task name", "activity", "name", "work element", "process", "step name"),
    "description": ("description", "details", "instruction", "instructions", "work instruction", "remarks", "notes", "desc"),
    "tools": ("tool", "tools", "equipment", "tooling", "resource", "resources", "tool s"),
    "parts": ("part", "parts", "material", "materials", "component", "components", "part list", "bom", "part s"),
    "time": ("time", "duration", "cycle time", "process time", "std time", "standard time", "task time", "seconds", "secs", "sec"),
    "after": ("after", "predecessor", "predecessors", "preceded by", "depends on", "prerequisites", "prerequisite", "follows", "prev"),
    "product": ("product", "product id", "model", "assembly", "article", "product no"),
    "kind": ("type", "product type", "family", "kind", "product family"),
}


def column_key(header: str) -> Optional[str]:
    h = header.strip().lower()
    h = re.sub(r"\((?:s|sec|secs|seconds|min)\)|\[(?:s|sec|min)\]", " ", h)
    h = re.sub(r"[^\w#]+", " ", h).strip()
    for key, names in ALIASES.items():
        if h in names:
            return key
    return None


@dataclass
class Row:
    line: int
    cells: dict[str, str] = field(default_factory=dict)


def map_header(headers: list[str], where: str) -> dict[int, str]:
    mapping: dict[int, str] = {}
    for i, h in enumerate(headers):
        key = column_key(h)
        if key and key not in mapping.values():
            mapping[i] = key
    if "operation" not in mapping.values() and "description" not in mapping.values():
        raise InputError(
            f"the table has no operation column (headers: {', '.join(h.strip() for h in headers)}); "
            "expected e.g. 'Operation' or 'Task'",
            where,
        )
    return mapping


def rows_to_steps(rows: list[Row], source: str, product_id: str) -> list[Step]:
    steps: list[Step] = []
    has_op = any(r.cells.get("op") for r in rows)
    refs: list[tuple[Step, list[str], str]] = []
    for position, row in enumerate(rows, start=1):
        where = f"{source}:{row.line}"
        c = row.cells
        operation = c.get("operation", "").strip()
        description = c.get("description", "").strip()
        if not operation and description:
            operation, _, description = description.partition(":")
        elif ":" in operation and not description:
            operation, _, description = operation.partition(":")
        operation, description = operation.strip().rstrip("."), description.strip()
        if not operation:
            raise InputError(f"step {position} of {product_id} has no operation", where)
        index = position
        if c.get("step", "").strip():
            raw = c["step"].strip().rstrip(".")
            if not raw.isdigit():
                raise InputError(f"step number {raw!r} is not a whole number", where)
            index = int(raw)
        step = Step(
            index=index,
            operation=operation,
            description=description,
            op_code=normalize_op_code(c.get("op", "")),
            op_type=classify(operation, description),
            duration=parse_time(c.get("time", ""), where),
            tools=split_list(c.get("tools", "")),
            parts=[parse_part(item) for item in split_list(c.get("parts", ""))],
            line=row.line,
            text=" | ".join(v for v in c.values() if v),
        )
        steps.append(step)
        if c.get("after", "").strip():
            refs.append((step, parse_refs(c["after"], where), where))
    by_code = {s.op_code.split()[-1] if s.op_code else "": s.index for s in steps if s.op_code}
    by_index = {str(s.index): s.index for s in steps}
    for step, items, where in refs:
        preds = []
        for ref in items:
            key = ref.lower().lstrip("0") or "0"
            if has_op and key in by_code:
                preds.append(by_code[key])
            elif ref in by_index:
                preds.append(by_index[ref])
            else:
                what = "operation" if has_op else "step"
                raise InputError(f"step {step.index} of {product_id} comes after {what} {ref}, which does not exist", where)
        step.predecessors = preds
    return steps


def group_products(
    rows: list[Row], source: str, default_id: Optional[str], default_kind: str, title: Optional[str], line: Optional[int]
) -> list[Product]:
    """Split rows by their product column (or use the default product) and build products in first-seen order."""
    groups: dict[str, list[Row]] = {}
    kinds: dict[str, str] = {}
    first_line: dict[str, int] = {}
    for row in rows:
        pid = row.cells.get("product", "").strip() or default_id
        if not pid:
            raise InputError("no product for this row (add a product column or a heading)", f"{source}:{row.line}")
        groups.setdefault(pid, []).append(row)
        first_line.setdefault(pid, row.line)
        if row.cells.get("kind", "").strip():
            kinds.setdefault(pid, row.cells["kind"].strip().lower())
    products = []
    for pid, prow in groups.items():
        products.append(
            Product(
                id=pid,
                kind=kinds.get(pid, default_kind),
                title=title if pid == default_id else None,
                steps=rows_to_steps(prow, source, pid),
                line=line if pid == default_id and line else first_line[pid],
            )
        )
    return products
