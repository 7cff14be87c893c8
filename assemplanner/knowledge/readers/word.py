"""Reader for Word documents (.docx): work instructions with headings and tables, or paragraphs (issue 12 §2).

A document with a step table (a header row with an Operation column and another known column)
is read like a Markdown work instruction: each table's product is named by the headings and
paragraphs above it ('Ball valve bv40 (rev. C)', 'Product: HC2', 'Product family: ...'),
by a product column, or by the file name; merged cells count in every cell they cover; a
paragraph between the product's name and its table ('Note: wear gloves.') is kept as a note with a
warning. A document without step tables is read as text, one paragraph a line, by the numbered or the
prose reader; Word's automatic list numbering is written out ('1. Install ...'), and heading
styles mark headings. Provenance is 'table 1 row 3' or 'paragraph 12' (tables and paragraphs
counted from the top of the body); a note names the paragraph too. python-docx is imported only here.
"""

from __future__ import annotations

import io
import re

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.naming import name_line
from assemplanner.knowledge.readers.office_text import read_lines
from assemplanner.knowledge.readers.tabular import Grid, Namer, grid_products, is_header

NAME = "docx"
_HEADING_STYLE = re.compile(r"^(?:heading\s*\d*|title|subtitle)$", re.IGNORECASE)


def _open(data: bytes, source: str):
    import zipfile

    import docx

    try:
        return docx.Document(io.BytesIO(data))
    except zipfile.BadZipFile:
        raise InputError(
            "not a .docx document (not a zip package: an old .doc, a protected document or another file?); "
            "save it from Word as .docx", source,
        ) from None
    except Exception as exc:  # python-docx raises KeyError, ValueError, PackageNotFoundError... on damaged files
        raise InputError(f"cannot read the Word document ({type(exc).__name__}: {str(exc)[:200]})", source) from None


def _blocks(data: bytes, source: str):
    """('paragraph', text, location, style, list kind) and ('table', rows, table number) in body order."""
    document = _open(data, source)
    try:
        return _walk(document)
    except Exception as exc:  # a damaged body (python-docx reads the XML lazily)
        raise InputError(f"cannot read the Word document ({type(exc).__name__}: {str(exc)[:200]})", source) from None


def _walk(document):
    from docx.table import Table

    out = []
    paragraphs = tables = 0
    counters: dict[str, int] = {}
    formats = _numbering_formats(document)
    for block in document.iter_inner_content():
        if isinstance(block, Table):
            tables += 1
            rows = [[cell.text.strip() for cell in row.cells] for row in block.rows]
            out.append(("table", rows, tables))
            continue
        paragraphs += 1
        style = block.style.name if block.style is not None else ""
        text = " ".join(block.text.split())
        if _HEADING_STYLE.match(style or ""):
            counters.clear()
        marker = _list_marker(block, style, formats, counters)
        out.append(("paragraph", text, f"paragraph {paragraphs}", style, marker))
    return out


def _numbering_formats(document) -> dict[tuple[str, str], str]:
    """(numId, ilvl) -> numFmt ('decimal', 'bullet', ...) from the numbering part, when there is one."""
    try:
        numbering = document.part.numbering_part.element
    except Exception:  # no numbering part
        return {}
    ns = {"w": "http://schemas.openxmlformats.org/wordprocessingml/2006/main"}
    w = "{%s}" % ns["w"]
    abstract = {}
    for a in numbering.findall("w:abstractNum", ns):
        for lvl in a.findall("w:lvl", ns):
            fmt = lvl.find("w:numFmt", ns)
            abstract[(a.get(w + "abstractNumId"), lvl.get(w + "ilvl"))] = fmt.get(w + "val") if fmt is not None else "decimal"
    out = {}
    for num in numbering.findall("w:num", ns):
        ref = num.find("w:abstractNumId", ns)
        if ref is None:
            continue
        for (aid, ilvl), fmt in abstract.items():
            if aid == ref.get(w + "val"):
                out[(num.get(w + "numId"), ilvl)] = fmt
    return out


def _list_marker(paragraph, style: str, formats, counters: dict[str, int]) -> str:
    """'1. ' for an automatically numbered paragraph, '- ' for a bullet, '' otherwise."""
    num_id = ilvl = None
    ppr = paragraph._p.pPr
    if ppr is not None and ppr.numPr is not None:
        num_id = ppr.numPr.numId.val if ppr.numPr.numId is not None else None
        ilvl = ppr.numPr.ilvl.val if ppr.numPr.ilvl is not None else 0
    if num_id is not None and str(num_id) != "0":
        fmt = formats.get((str(num_id), str(ilvl)), "decimal")
        key = f"{num_id}/{ilvl}"
    elif re.match(r"^list\s+number", style or "", re.IGNORECASE):
        fmt, key = "decimal", style
    elif re.match(r"^list\s+bullet", style or "", re.IGNORECASE):
        fmt, key = "bullet", style
    else:
        return ""
    if fmt in ("bullet", "none"):
        return "- "
    counters[key] = counters.get(key, 0) + 1
    return f"{counters[key]}. "


def read(data: bytes, source: str) -> list[Product]:
    blocks = _blocks(data, source)
    step_tables = [b for b in blocks if b[0] == "table" and any(is_header(r) for r in b[1])]
    if step_tables:
        namer = Namer(source, keep_notes=True)
        seq = []
        for b in blocks:
            if b[0] == "paragraph":
                _, text, location, style, marker = b
                seq.append(("line", text, location, bool(_HEADING_STYLE.match(style or ""))))
            else:
                _, rows, number = b
                width = max((len(r) for r in rows), default=0)
                cells = [r + [""] * (width - len(r)) for r in rows]
                seq.append(("grid", Grid(cells, lambda r, c, n=number: f"table {n} row {r + 1} column {c + 1}",
                                         lambda r, n=number: f"table {n} row {r + 1}")))
        return grid_products(seq, source, namer)
    lines = []
    for b in blocks:
        if b[0] == "table":  # a table without a step header: its rows as lines
            for r, row in enumerate(b[1], start=1):
                lines.append((" ".join(dict.fromkeys(c for c in row if c)), f"table {b[2]} row {r}"))
            continue
        _, text, location, style, marker = b
        if _HEADING_STYLE.match(style or "") and text:
            name = name_line(text, heading=True)
            if name is None:
                lines.append(("", location))  # a heading that names no product ('Safety') is no step
                continue
            text = "# " + text
        lines.append((marker + text if text else "", location))
    return read_lines(lines, source, "Word document")


def text(data: bytes, source: str) -> str:
    """The document as text (for the LLM extractor): paragraphs, and table rows with ' | '."""
    out = []
    for b in _blocks(data, source):
        if b[0] == "table":
            out += [" | ".join(row) for row in b[1]]
        else:
            out.append(b[4] + b[1])
    return "\n".join(out)
