"""Reading faults the held-out QA set writers reported (blind150-blind230 READMEs), one test each.

Each test fails on the readers before its fix.
"""

from __future__ import annotations

from pathlib import Path

from assemplanner.knowledge.ingest import read_document
from kbtools import write


def one(path: Path, fmt: str = "auto"):
    doc, _ = read_document(path, fmt)
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


# ---------------------------------------------------------------------------- CSV (blind209)


def test_csv_title_row_of_a_label_cell_and_a_name_cell_gives_the_name_its_kind(tmp_path):
    """'Routing sheet,level compensator LVC3': the first cell is a label, not a word of the kind."""
    body = "Op,Operation,Tools,Parts,Time (s)\n10,Load body,fixture,1 body p1,20\n"
    p = one(write(tmp_path / "a.csv", "Routing sheet,level compensator LVC3\n" + body))
    assert (p.id, p.kind) == ("LVC3", "level compensator")
    p = one(write(tmp_path / "b.csv", "Product,Ball valve BV40,,\n" + body))
    assert (p.id, p.kind) == ("BV40", "ball valve")
    # A first cell that is no label by itself stays a word of the name.
    p = one(write(tmp_path / "c.csv", "Ball valve,BV40\n" + body))
    assert (p.id, p.kind) == ("BV40", "ball valve")


def test_xlsx_title_row_of_a_label_cell_and_a_name_cell(tmp_path):
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Sheet1"
    ws.append(["Routing sheet", "level compensator LVC3"])
    ws.append([])
    ws.append(["Op", "Operation", "Tools", "Time (s)"])
    ws.append([10, "Load body", "fixture", 20])
    wb.save(tmp_path / "r.xlsx")
    p = one(tmp_path / "r.xlsx")
    assert (p.id, p.kind) == ("LVC3", "level compensator")


def test_csv_note_line_above_the_header_is_kept_as_a_note(tmp_path):
    """A 'Note: ...' line of a routing sheet is a note with a warning, as in Markdown, the workbook and the text layouts."""
    body = "Op,Operation,Tools,Parts,Time (s)\n10,Load body,fixture,1 body p1,20\n"
    p = one(write(tmp_path / "a.csv", "Routing sheet,level compensator LVC3\nNote: spring-loaded mount, wear gloves.\n" + body))
    assert p.kind == "level compensator" and len(p.steps) == 1
    assert p.notes == ["line 2 above the first step is read as a note, not a step: 'Note: spring-loaded mount, wear gloves.'"]
    # Where the product column (or the file name) names the product, the preamble's lines are notes all the same.
    p = one(write(tmp_path / "b.csv", "Note: wear gloves.\nProduct,Operation,Time (s)\npump PM2,Load body,20\n"))
    assert p.id == "PM2" and p.notes == ["line 1 above the first step is read as a note, not a step: 'Note: wear gloves.'"]
    p = one(write(tmp_path / "pm3.csv", "Spring-loaded cup mount, station 3\nOperation,Time (s)\nLoad body,20\n"))
    assert p.id == "pm3" and p.notes == [
        "line 1 above the first step is read as a note, not a step: 'Spring-loaded cup mount, station 3'"]
