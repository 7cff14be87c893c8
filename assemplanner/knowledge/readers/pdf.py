"""Reader for text-based PDF documents (issue 12 §2): their step tables, or their text.

Pages are read in order with pdfplumber. Ruled tables whose first row is a step header
(tabular.py) are step tables, named like Markdown ones by the text above them (a large-print
title counts as a heading: 'Ball valve bv40 (rev. C)', 'Product: HC2', 'Product family: ...'),
by a product column, or by the file name; a table that goes on over the next page without a
header goes on as the same table; a cell's wrapped text is one cell; a line between the title and
the table is kept as a note with a warning ('page 1 line 2 above the first step ...'). When there is no ruled step
table, tables aligned by whitespace are tried. A PDF without step tables is read as text: lines
are joined into paragraphs again (a line that runs to the right margin goes on in the next one,
unless the next one starts a step or a heading) and read by the numbered or the prose reader.
Provenance is 'page 2 table 1 row 3' or 'page 2 line 7'. A PDF with no text layer (a scan) is
refused, saying so. pdfplumber is imported only here.
"""

from __future__ import annotations

import io
import re
import statistics

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.office_text import read_lines
from assemplanner.knowledge.readers.tabular import Grid, Namer, grid_products, is_header

NAME = "pdf"
MAX_PAGES = 2000
_STEP_START = re.compile(r"^(?:step\s+)?\d+\s*[.):]\s+\S|^[-*\u2022]\s+\S", re.IGNORECASE)
_OPERATION_START = re.compile(r"^[A-Z][\w'-]*(?:\s+[\w'-]+){0,5}:\s")
_TEXT_TABLES = {"vertical_strategy": "text", "horizontal_strategy": "text"}


def _quiet() -> None:
    """pdfminer logs every oddity of a damaged file on the root handler; the library never prints."""
    import logging

    for name in ("pdfminer", "pdfplumber"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def _pages(data: bytes, source: str):
    import pdfplumber

    _quiet()

    if not data.lstrip().startswith(b"%PDF"):
        raise InputError("not a PDF file (it does not start with %PDF)", source)
    try:
        pdf = pdfplumber.open(io.BytesIO(data))
        pages = pdf.pages
    except Exception as exc:  # pdfminer raises its own syntax, password and EOF errors
        kind = type(exc).__name__
        hint = "password-protected" if "password" in (kind + str(exc)).lower() else "damaged or not a PDF"
        raise InputError(f"cannot read the PDF ({hint}: {kind} {str(exc)[:160]})".rstrip(), source) from None
    if len(pages) > MAX_PAGES:
        raise InputError(f"the PDF has {len(pages)} pages; more than {MAX_PAGES} is no process document", source)
    return pdf, pages


def _page_content(page, number: int, source: str, strategy=None):
    """Text lines outside tables and the page's tables, each with its vertical position."""
    try:
        tables = page.find_tables(strategy) if strategy else page.find_tables()
        lines = page.extract_text_lines()
    except Exception as exc:
        raise InputError(
            f"cannot read the text of the page ({type(exc).__name__}: {str(exc)[:160]})", f"{source}:page {number}"
        ) from None
    sizes = [c.get("size", 0) for line in lines for c in line.get("chars", [])]
    body = statistics.median(sizes) if sizes else 0

    def inside(line, table) -> bool:
        x0, top, x1, bottom = table.bbox
        mid = (line["top"] + line["bottom"]) / 2
        return top - 1 <= mid <= bottom + 1 and line["x0"] >= x0 - 1 and line["x1"] <= x1 + 1

    kept_tables = []
    for t in tables:
        rows = [[(c or "").strip() for c in row] for row in t.extract()]
        if rows and max(len(r) for r in rows) >= 2:
            kept_tables.append((t, rows))
    items = []
    for k, line in enumerate(lines, start=1):
        if any(inside(line, t) for t, _ in kept_tables):
            continue
        size = max((c.get("size", 0) for c in line.get("chars", [])), default=0)
        items.append((line["top"], "line", line, k, bool(body) and size >= 1.2 * body))
    for n, (t, rows) in enumerate(kept_tables, start=1):
        items.append((t.bbox[1], "table", rows, n, False))
    items.sort(key=lambda it: (it[0], it[1] != "line"))
    return items


def read(data: bytes, source: str) -> list[Product]:
    pdf, pages = _pages(data, source)
    try:
        return _read(pdf, pages, source)
    except InputError:
        raise
    except Exception as exc:  # pdfminer parses lazily: a damaged object fails when its page is read
        raise InputError(f"cannot read the PDF (damaged: {type(exc).__name__} {str(exc)[:160]})".rstrip(), source) from None
    finally:
        pdf.close()


def _read(pdf, pages, source: str) -> list[Product]:
    if not any(page.chars for page in pages):
        images = sum(len(page.images) for page in pages)
        scan = f" (only {images} image{'s' if images > 1 else ''}: a scanned document?)" if images else ""
        raise InputError(
            f"the PDF has no text layer{scan}; run OCR on it first (e.g. ocrmypdf) or give the document as text",
            f"{source}:page 1",
        )
    content = [(number, _page_content(page, number, source)) for number, page in enumerate(pages, start=1)]
    if not _has_step_table(content):
        aligned = [(number, _page_content(page, number, source, _TEXT_TABLES)) for number, page in enumerate(pages, start=1)]
        if _has_step_table(aligned):
            content = aligned
    if _has_step_table(content):
        return grid_products(_table_blocks(content), source, Namer(source, keep_notes=True))
    return read_lines(_paragraphs(content), source, "PDF")


def _has_step_table(content) -> bool:
    return any(kind == "table" and any(is_header(r) for r in rows[:3]) for _, items in content for _, kind, rows, _, _ in items)


def _table_blocks(content):
    blocks = []
    last = None  # the grid a table on the next page goes on from: (cells, locations)
    for number, items in content:
        for _, kind, obj, k, big in items:
            if kind == "line":
                blocks.append(("line", obj["text"], f"page {number} line {k}", big))
                last = None
                continue
            rows = obj
            locations = [f"page {number} table {k} row {r}" for r in range(1, len(rows) + 1)]
            width = max(len(r) for r in rows)
            rows = [r + [""] * (width - len(r)) for r in rows]
            if last is not None and not is_header(rows[0]) and width == len(last[0][0]):
                last[0].extend(rows)
                last[1].extend(locations)
                continue
            cells, locs = rows, locations
            blocks.append(("grid", Grid(cells, lambda r, c, locs=locs: locs[r], wrapped=True)))
            last = (cells, locs)
    return blocks


def _paragraphs(content) -> list[tuple[str, str]]:
    """Text lines joined into paragraphs again: (text, location of its first line)."""
    out: list[tuple[str, str]] = []
    lines = [(number, k, obj, big) for number, items in content for _, kind, obj, k, big in items if kind == "line"]
    tables = [(number, k, obj) for number, items in content for _, kind, obj, k, _ in items if kind == "table"]
    if not lines and tables:
        for number, k, rows in tables:
            out += [(" ".join(c for c in row if c), f"page {number} table {k} row {r}") for r, row in enumerate(rows, 1)]
        return out
    right = max((obj["x1"] for _, _, obj, _ in lines), default=0)
    left = min((obj["x0"] for _, _, obj, _ in lines), default=0)
    pitches = [b[2]["top"] - a[2]["top"] for a, b in zip(lines, lines[1:]) if a[0] == b[0] and b[2]["top"] > a[2]["top"]]
    pitch = statistics.median(pitches) if pitches else 0
    previous = None
    for number, k, obj, big in lines:
        text = obj["text"].strip()
        location = f"page {number} line {k}"
        if previous is not None and out and not big and not previous[3]:
            p_number, _, p_obj, _ = previous
            full = p_obj["x1"] >= right - 0.08 * (right - left)
            gap = p_number == number and pitch and obj["top"] - p_obj["top"] > 1.6 * pitch
            ended = bool(re.search(r"[.!?:]$", out[-1][0]))
            starts = _STEP_START.match(text) or (ended and (_OPERATION_START.match(text) or _short_sentence(text)))
            if full and not gap and not starts and not _would_fit(p_obj, obj, right):
                out[-1] = (out[-1][0] + " " + text, out[-1][1])
                previous = (number, k, obj, big)
                continue
        if previous is not None and (big or (previous[0] == number and pitch and obj["top"] - previous[2]["top"] > 1.6 * pitch)):
            out.append(("", location))
        out.append((text, location))
        if big:
            out.append(("", location))
        previous = (number, k, obj, big)
    return out


def _would_fit(previous, line, right: float) -> bool:
    """Whether the line's first word had room at the end of the line before: then that line ended by choice."""
    words = line["text"].split()
    if not words or not line["text"]:
        return False
    per_char = (line["x1"] - line["x0"]) / max(1, len(line["text"]))
    return previous["x1"] + per_char * (len(words[0]) + 1) < right - per_char


def _short_sentence(text: str) -> bool:
    """'High-pressure air blow.': a whole short step, not the tail of a wrapped one."""
    return bool(re.match(r"^[A-Z]", text)) and len(text.split()) <= 4 and text.endswith((".", "!", "?"))


def text(data: bytes, source: str) -> str:
    """The PDF's text (for the LLM extractor)."""
    pdf, pages = _pages(data, source)
    try:
        return "\n\n".join(page.extract_text() or "" for page in pages)
    except Exception as exc:
        raise InputError(f"cannot read the PDF (damaged: {type(exc).__name__} {str(exc)[:160]})".rstrip(), source) from None
    finally:
        pdf.close()
