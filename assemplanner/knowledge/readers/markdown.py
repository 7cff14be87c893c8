"""Reader for Markdown work instructions whose steps are in a table.

    # Ball valve bv40 (rev. C)

    | Op | Operation      | Description               | Tools        | Parts                        | Time (s) | After |
    |----|----------------|---------------------------|--------------|------------------------------|----------|-------|
    | 10 | Install O-ring | Fit O-ring onto the seat. | O-ring tool  | 1 O-ring p201; 1 seat p202   | 124      |       |

Each product is named above its table and recognised by what the line holds, an ID token with
or without a kind (naming.py): a heading ("# Work instruction: hydraulic cylinder HC2",
"## HC2 — double-acting hydraulic cylinder", "# Assembly process for valve prv1"), a line
"Product: HC2", or a plain title line right above the table, with an optional "Product family:"
line; else the file name. A table with a product column may hold several products. Header names
vary (tabular.py). Other text is ignored; a product heading with no table before the next
heading is an error, and so is one product in two tables.
"""

from __future__ import annotations

import re

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.tabular import Namer, Row, group_products, header_keys, read_header

NAME = "markdown"

_SEPARATOR = re.compile(r"^\s*\|?\s*:?-{2,}:?\s*(\|\s*:?-{2,}:?\s*)*\|?\s*$")
_SETEXT = re.compile(r"^\s*(?:=+|-+)\s*$")


def _table_start(line: str, next_line: str) -> bool:
    """A header row over a separator row; the outer pipes are optional ('Op | Operation | Time' over '---|---|---')."""
    if not _SEPARATOR.match(next_line) or "|" not in line:
        return False
    return line.strip().startswith("|") or "|" in next_line and len(_cells(line)) == len(_cells(next_line))


def _is_row(line: str, width: int) -> bool:
    s = line.strip()
    return s.startswith("|") or (bool(s) and "|" in s and len(_cells(s)) >= min(2, width))


def _steps_header(headers: list[str]) -> bool:
    """An Operation column, or a Description column with another known one (not a revision table's Description)."""
    keys = set(header_keys(headers).values())
    return "operation" in keys or "description" in keys and len(keys) >= 2


def detect(text: str) -> float:
    lines = text.splitlines()
    for a, b in zip(lines, lines[1:]):
        if _table_start(a, b):
            return 0.9
    return 0.0


def _cells(line: str) -> list[str]:
    body = line.strip()
    if body.startswith("|"):
        body = body[1:]
    if body.endswith("|") and not body.endswith("\\|"):
        body = body[:-1]
    parts = re.split(r"(?<!\\)\|", body)
    return [p.strip().replace("\\|", "|") for p in parts]


def read(text: str, source: str) -> list[Product]:
    lines = text.splitlines()
    products: list[Product] = []
    namer = Namer(source, keep_notes=True)
    # A document with a step table may hold other tables too (a revision history, a parts list):
    # those are skipped with a note. With no step table at all, the first table's error stands.
    starts = [k for k in range(len(lines) - 1) if _table_start(lines[k], lines[k + 1])]
    any_steps = any(_steps_header(_cells(lines[k])) for k in starts)
    skipped: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if i + 1 < len(lines) and _table_start(line, lines[i + 1]):
            headers = _cells(line)
            j = i + 2
            if any_steps and not _steps_header(headers):
                while j < len(lines) and _is_row(lines[j], len(headers)):
                    j += 1
                shown = ", ".join(h for h in headers if h)[:80]
                skipped.append(f"the table at line {i + 1} ({shown}) is no step table (no operation column); not read")
                i = j
                continue
            header = read_header(headers, f"{source}:{i + 1}")
            header.where = f"line {i + 1}"
            rows: list[Row] = []
            records: list[list[str]] = []
            while j < len(lines) and _is_row(lines[j], len(headers)):
                cells = _cells(lines[j])
                if any(c for c in cells):
                    rows.append(Row(j + 1, header.cells(cells)))
                    records.append(cells)
                j += 1
            if not rows:
                raise InputError("the step table is empty", f"{source}:{i + 1}")
            products += group_products(rows, source, namer.table(), f"{source}:{i + 1}", header.notes(records))
            i = j
            continue
        if _SETEXT.match(line) and i > 0 and lines[i - 1].strip() and "|" not in lines[i - 1]:
            i += 1  # the underline of a heading already read below
            continue
        setext = i + 1 < len(lines) and bool(lines[i + 1].strip()) and bool(_SETEXT.match(lines[i + 1]))
        namer.line(line, line=i + 1, heading=setext and not line.lstrip().startswith("#"))
        i += 1
    namer.finish()
    if not products:
        raise InputError("no step table found (expected a Markdown table under a product heading)", f"{source}:1")
    for product in products:
        product.notes += skipped
    return products
