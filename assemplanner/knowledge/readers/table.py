"""Reader for CSV/TSV routing sheets: one row per step, flexible headers (see tabular.py).

The product comes from a product column, else from a heading line before the header
('# Assembly process for pump pm2', or a line holding only the product ID), else from the
file name ('prv1.csv' -> prv1). List cells separate items with ';'. The delimiter (',', ';',
tab) is detected from the header line.
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import PurePath

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.common import heading
from assemplanner.knowledge.readers.tabular import Row, column_key, group_products, map_header

NAME = "table"


def detect(text: str) -> float:
    first = next((ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")), "")
    for delim in ("\t", ";", ","):
        cells = first.split(delim)
        if len(cells) >= 2 and any(column_key(c) in ("operation", "description") for c in cells):
            return 0.8
    return 0.0


def read(text: str, source: str) -> list[Product]:
    lines = text.splitlines()
    title = None
    kind = "product"
    default_id = None
    head_line = None
    start = 0
    # Lines before the header row: a heading or a bare product ID.
    for i, line in enumerate(lines):
        stripped = line.strip().strip(",;\t").strip()
        if not stripped:
            continue
        h = heading(stripped)
        if h:
            kind, default_id, title, head_line = h[0], h[1], stripped.lstrip("#").strip(), i + 1
            continue
        if stripped.startswith("#"):
            continue
        start = i
        break
    else:
        raise InputError("the routing sheet is empty (no header row)", f"{source}:1")
    header_line = lines[start]
    delim = max(("\t", ";", ","), key=header_line.count)
    if header_line.count(delim) == 0:
        raise InputError("cannot find the column delimiter (expected ',', ';' or tab)", f"{source}:{start + 1}")
    body = "\n".join(lines[start:])
    reader = csv.reader(io.StringIO(body), delimiter=delim)
    try:
        headers = next(reader)
    except (StopIteration, csv.Error) as exc:
        raise InputError(f"cannot read the header row: {exc}", f"{source}:{start + 1}") from None
    mapping = map_header(headers, f"{source}:{start + 1}")
    rows: list[Row] = []
    try:
        for record in reader:
            line = start + reader.line_num
            if not any(cell.strip() for cell in record):
                continue
            if len(record) > len(headers) and any(c.strip() for c in record[len(headers):]):
                raise InputError(
                    f"row has {len(record)} cells but the header has {len(headers)} (quote cells that contain '{delim}')",
                    f"{source}:{line}",
                )
            rows.append(Row(line, {key: record[k] if k < len(record) else "" for k, key in mapping.items()}))
    except csv.Error as exc:
        raise InputError(f"malformed row: {exc}", f"{source}:{start + reader.line_num}") from None
    if not rows:
        raise InputError("the routing sheet has a header but no rows", f"{source}:{start + 1}")
    if default_id is None and "product" not in mapping.values():
        stem = PurePath(source).stem
        if re.fullmatch(r"[A-Za-z][\w.-]*\d[\w.-]*|\d[\w.-]*", stem):
            default_id = stem
    return group_products(rows, source, default_id, kind, title, head_line)
