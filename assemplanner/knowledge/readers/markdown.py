"""Reader for Markdown work instructions whose steps are in a table.

    # Assembly process for pressure reducing valve prv1

    | Op | Operation      | Description               | Tools        | Parts                        | Time (s) | After |
    |----|----------------|---------------------------|--------------|------------------------------|----------|-------|
    | 10 | Install O-ring | Fit O-ring onto the seat. | O-ring tool  | 1 O-ring p201; 1 seat p202   | 124      |       |

Each product is a heading followed by a table (header names vary: see tabular.py); a table
with a product column may hold several products under one heading. Text between tables is
ignored; a heading with no table before the next heading is an error, and so is one
product in two tables.
"""

from __future__ import annotations

import re

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.common import heading
from assemplanner.knowledge.readers.tabular import Row, group_products, map_header

NAME = "markdown"

_SEPARATOR = re.compile(r"^\s*\|?\s*:?-{2,}:?\s*(\|\s*:?-{2,}:?\s*)*\|?\s*$")


def detect(text: str) -> float:
    lines = text.splitlines()
    for a, b in zip(lines, lines[1:]):
        if a.strip().startswith("|") and _SEPARATOR.match(b):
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
    head: tuple[str, str] | None = None
    head_line = None
    head_title = None
    head_used = False
    i = 0
    while i < len(lines):
        line = lines[i]
        h = heading(line) if line.lstrip().startswith("#") or not line.lstrip().startswith("|") else None
        if h:
            if head and not head_used:
                raise InputError(f"product {head[1]} has no step table", f"{source}:{head_line}")
            head, head_line, head_title, head_used = h, i + 1, line.lstrip("#").strip(), False
            i += 1
            continue
        if line.strip().startswith("|") and i + 1 < len(lines) and _SEPARATOR.match(lines[i + 1]):
            headers = _cells(line)
            mapping = map_header(headers, f"{source}:{i + 1}")
            rows: list[Row] = []
            j = i + 2
            while j < len(lines) and lines[j].strip().startswith("|"):
                cells = _cells(lines[j])
                if any(c for c in cells):
                    rows.append(Row(j + 1, {key: cells[k] if k < len(cells) else "" for k, key in mapping.items()}))
                j += 1
            if not rows:
                raise InputError("the step table is empty", f"{source}:{i + 1}")
            default_id = head[1] if head else None
            products += group_products(
                rows, source, default_id, head[0] if head else "product", head_title, head_line
            )
            head_used = True
            i = j
            continue
        i += 1
    if head and not head_used:
        raise InputError(f"product {head[1]} has no step table", f"{source}:{head_line}")
    if not products:
        raise InputError("no step table found (expected a Markdown table under a product heading)", f"{source}:1")
    return products
