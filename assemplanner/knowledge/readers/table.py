"""Reader for CSV/TSV routing sheets: one row per step, flexible headers (see tabular.py).

The product comes from a product column (its cells split into kind and ID: 'ball valve bv40'),
else from the lines above the header row, read like headings (naming.py: '# Assembly process
for pump pm2', 'Hydraulic cylinder HC2' over 'Product family: hydraulic cylinders',
'Product:,HC2', 'Routing sheet,Ball valve BV40': a first cell that is a label reads as 'label: value'),
else from the file name ('prv1.csv', 'ball_valve_bv40.csv'). Any other line above the header
('Note: wear gloves.', 'Line 2 - hub cell') is kept as a note of the table's products, a warning
with its line, as Markdown keeps one. List cells separate items with ';'. The delimiter (',', ';',
tab) is detected from the header line.
"""

from __future__ import annotations

import csv
import io

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.tabular import Namer, Row, column_key, group_products, is_header, map_header, read_header, row_line

NAME = "table"
_DELIMITERS = ("\t", ";", ",")


def detect(text: str) -> float:
    for line in text.splitlines()[:50]:
        if line.strip() and not line.lstrip().startswith("#"):
            for delim in _DELIMITERS:
                cells = line.split(delim)
                if len(cells) >= 2 and any(column_key(c) in ("operation", "description") for c in cells):
                    return 0.8
    return 0.0


def _header_delimiter(line: str):
    for delim in sorted(_DELIMITERS, key=line.count, reverse=True):
        if line.count(delim) and is_header(next(csv.reader([line], delimiter=delim), [])):
            return delim
    return None


def read(text: str, source: str) -> list[Product]:
    lines = text.splitlines()
    namer = Namer(source, keep_notes=True, unnamed_notes=True)
    start = None
    delim = None
    for i, line in enumerate(lines):
        if not line.strip():
            continue
        delim = _header_delimiter(line)
        if delim:
            start = i
            break
    if start is None:
        first = next((i for i, ln in enumerate(lines) if ln.strip()), None)
        if first is None:
            raise InputError("the routing sheet is empty (no header row)", f"{source}:1")
        with_cells = [i for i, ln in enumerate(lines) if ln.strip() and any(d in ln for d in _DELIMITERS)]
        if not with_cells:
            raise InputError(
                "no header row (expected a row of column names separated by ',', ';' or tab, e.g. 'Operation,Time,Tools')",
                f"{source}:{first + 1}",
            )
        candidate = lines[with_cells[0]]
        d = max(_DELIMITERS, key=candidate.count)
        map_header(next(csv.reader([candidate], delimiter=d), []), f"{source}:{with_cells[0] + 1}")
        raise InputError("no header row with an Operation column and another known column (e.g. Time, Tools, Parts)",
                         f"{source}:{with_cells[0] + 1}")
    # Lines above the header: a heading, a title, 'Product:,HC2', 'Product family;hydraulic cylinders'.
    for i in range(start):
        cells = [c.strip() for c in next(csv.reader([lines[i]], delimiter=delim), [])] if lines[i].strip() else []
        namer.line(row_line(cells) if len(cells) > 1 else lines[i], line=i + 1, as_written=lines[i].strip().rstrip(delim).strip())
    body = "\n".join(lines[start:])
    reader = csv.reader(io.StringIO(body), delimiter=delim)
    try:
        headers = next(reader)
    except (StopIteration, csv.Error) as exc:
        raise InputError(f"cannot read the header row: {exc}", f"{source}:{start + 1}") from None
    header = read_header(headers, f"{source}:{start + 1}")
    header.where = f"line {start + 1}"
    rows: list[Row] = []
    records: list[list[str]] = []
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
            rows.append(Row(line, header.cells(record)))
            records.append(record)
    except csv.Error as exc:
        raise InputError(f"malformed row: {exc}", f"{source}:{start + reader.line_num}") from None
    if not rows:
        raise InputError("the routing sheet has a header but no rows", f"{source}:{start + 1}")
    context = namer.table()
    namer.finish()
    return group_products(rows, source, context, f"{source}:{start + 1}", header.notes(records))
