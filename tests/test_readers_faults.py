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


# ---------------------------------------------------------------------------- prose layout (blind208)

PROSE_TITLE = "Assembly process for roof rail splice kit RSK6\n\n"


def test_prose_time_sentence_is_the_steps_time(tmp_path):
    p = one(write(tmp_path / "r.txt", PROSE_TITLE
                  + "Position rails: lay rail section p1 and rail section p2 on the bench. Time: 45 s.\n"
                  + "Fit plate: place splice plate p3 over the joint. Duration: 1.5 min. The rail is the base part.\n"
                  + "Tighten bolts: tighten 4 bolts p4 with a torque wrench.\nTime: 30 s\n"))
    assert [s.duration for s in p.steps] == [45, 90, 30]
    assert p.steps[0].description == "lay rail section p1 and rail section p2 on the bench."
    assert len(p.steps) == 3 and p.steps[2].operation == "Tighten bolts"  # the Time line is no step of its own


def test_prose_unreadable_time_is_an_error_with_its_line(tmp_path):
    import pytest

    from assemplanner.errors import InputError

    with pytest.raises(InputError) as err:
        one(write(tmp_path / "r.txt", PROSE_TITLE + "Position rails: lay rail p1. Time: a while.\n"))
    assert err.value.where.endswith("r.txt:3") and "time" in err.value.message


def test_prose_tools_and_after_sentences_are_read(tmp_path):
    p = one(write(tmp_path / "r.txt", PROSE_TITLE + "Position rails: lay rail p1 on the bench.\n"
                  + "Check joint: check the joint p1. Tools: feeler gauge and square. After: 1.\n"))
    assert p.steps[1].tools == ["feeler gauge", "square"] and p.steps[1].predecessors == [1]


def test_prose_introductory_sentence_is_a_note_not_step_1(tmp_path):
    p = one(write(tmp_path / "r.txt", PROSE_TITLE
                  + "Two rail sections are joined on the bench before the kit goes out to the roof crew.\n"
                  + "Position rails: lay rail section p1 and rail section p2 on the bench.\nLaser marking.\n"))
    assert [s.operation for s in p.steps] == ["Position rails", "Laser marking"]
    assert p.notes == ["line 3 above the first step is read as a note, not a step: "
                       "'Two rail sections are joined on the bench before the kit goes out to the roof...'"]
    # An operation's name without a colon is still a step, also the first one (the paper's cm17 'Laser marking.').
    p = one(write(tmp_path / "s.txt", PROSE_TITLE + "Laser marking.\nPosition rails: lay rail p1 on the bench.\n"))
    assert [s.operation for s in p.steps] == ["Laser marking", "Position rails"] and p.notes == []


def test_prose_tool_list_with_and(tmp_path):
    p = one(write(tmp_path / "r.txt", PROSE_TITLE
                  + "Check joint: check the joint using a straightedge and make sure the rail faces are flush.\n"
                  + "Tighten bolts: tighten 4 bolts p4 with a torque wrench and a hex key.\n"
                  + "Fit plate: using a hex key, a mallet and a torque wrench, fit splice plate p3.\n"
                  + "Seat plate: place the plate in the assembly fixture and the press.\n"))
    assert [s.tools for s in p.steps] == [["straightedge"], ["torque wrench", "hex key"],
                                          ["hex key", "mallet", "torque wrench"], ["assembly fixture", "press"]]


# ---------------------------------------------------------------------------- prose parts (blind169, 211, 217)


def test_prose_two_parts_named_with_numbers_joined_by_and(tmp_path):
    """The paper's cm16 step 23: 'install pin insulator terminal 1 into the pin part and terminal 2 into the pin part'."""
    p = one(write(tmp_path / "r.txt", "Assembly process for connector cx1\n\n"
                  "Install socket insulator: install pin insulator terminal 1 into the pin part and terminal 2 into the pin part.\n"
                  "Install contact: install terminal 1 and terminal 2 into the housing.\n"
                  "Install spring: install the spring into the housing and the cover.\n"
                  "Install bearing: install the bearing and press it home.\n"))
    assert [[u.name for u in s.parts] for s in p.steps] == [
        ["pin insulator terminal 1", "terminal 2"], ["terminal 1", "terminal 2"], ["spring"], ["bearing"]]


def test_prose_part_number_with_a_count_and_no_name(tmp_path):
    """'2 x p1234' is 2 of part p1234 (named by its number), not a part named 'x'; a role sentence that names the
    one part the step names only by its number names that part, not another one without an ID."""
    p = one(write(tmp_path / "r.txt", "Assembly process for widget wg3\n\n"
                  "Fit screws: fit 2 x p1234 into the housing. The housing is the base part.\n"
                  "Fit pins: fit 3 pcs p77 into housing p9. The housing is the base part, and the pins are the assembly part.\n"))
    first, second = p.steps
    assert [(u.name, u.part_number, u.quantity, u.role) for u in first.parts] == [
        ("p1234", "p1234", 2, None), ("housing", None, None, "base")]
    assert [(u.name, u.part_number, u.quantity, u.role) for u in second.parts] == [
        ("pins", "p77", 3, "assembly"), ("housing", "p9", None, "base")]


# ---------------------------------------------------------------------------- office documents (blind210, 221)


def test_docx_note_names_its_paragraph(tmp_path):
    """The note of a Word document says 'paragraph 2', as the document counts, not 'line 2' of the reader's text."""
    import docx

    d = docx.Document()
    d.add_heading("Seat damper SDS2", 1)
    d.add_paragraph("Note: check the rivet press setting first.")
    d.add_paragraph("1. Load frame: put frame p1 into the fixture. Tool: fixture.")
    d.save(tmp_path / "sds2.docx")
    p = one(tmp_path / "sds2.docx")
    # (a one-step numbered list under a note is the numbered layout: the note is no unnumbered step)
    assert p.location == "paragraph 1" and p.steps[0].location == "paragraph 3" and p.steps[0].operation == "Load frame"
    assert p.notes == ["paragraph 2 above the first step is read as a note, not a step: 'Note: check the rivet press setting first.'"]


def test_docx_and_pdf_line_between_title_and_step_table_is_kept_as_a_note(tmp_path):
    """As Markdown and the workbook keep it: a Word paragraph or a PDF line between the title and the table."""
    import docx
    from fpdf import FPDF

    rows = [["Operation", "Tools", "Time (s)"], ["Load frame", "fixture", "10"], ["Rivet plate", "rivet press", "20"]]
    d = docx.Document()
    d.add_heading("Seat damper SDS3", 1)
    d.add_paragraph("Note: check the rivet press setting first.")
    table = d.add_table(rows=3, cols=3)
    for r, row in enumerate(rows):
        for c, value in enumerate(row):
            table.cell(r, c).text = value
    d.save(tmp_path / "sds3.docx")
    p = one(tmp_path / "sds3.docx")
    assert len(p.steps) == 2
    assert p.notes == ["paragraph 2 above the first step is read as a note, not a step: 'Note: check the rivet press setting first.'"]
    pdf = FPDF()
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 16)
    pdf.cell(0, 10, "Seat damper SDS4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", size=9)
    pdf.cell(0, 8, "Note: check the rivet press setting first.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table() as t:
        for row in rows:
            cells = t.row()
            for value in row:
                cells.cell(value)
    pdf.output(str(tmp_path / "sds4.pdf"))
    p = one(tmp_path / "sds4.pdf")
    assert len(p.steps) == 2
    assert p.notes == ["page 1 line 2 above the first step is read as a note, not a step: 'Note: check the rivet press setting first.'"]


# ---------------------------------------------------------------------------- names and kinds (blind189, 213, 43)


def test_kind_with_a_word_that_looks_like_a_revision(tmp_path):
    """'Quick-release wheel axle QRA5': '-release wheel' is no revision ('release 2', 'rev. A' are)."""
    steps = "\n1. Fit axle: fit axle p1. Time: 5 s.\n"
    assert one(write(tmp_path / "a.txt", "Quick-release wheel axle QRA5\n" + steps)).kind == "quick-release wheel axle"
    p = one(write(tmp_path / "b.md", "# Quick-release wheel axle QRA5 rev. A\n\n| Operation | Time |\n|---|---|\n| Fit | 5 |\n"))
    assert (p.id, p.kind) == ("QRA5", "quick-release wheel axle")
    p = one(write(tmp_path / "c.md", "# Wheel axle QRA6 release 2\n\n| Operation | Time |\n|---|---|\n| Fit | 5 |\n"))
    assert (p.id, p.kind) == ("QRA6", "wheel axle")


def test_kind_keeps_a_capital_letter_that_names_a_shape(tmp_path):
    p = one(write(tmp_path / "a.md", "# T-track fence lock TFL7\n\n| Operation | Time |\n|---|---|\n| Fit | 5 |\n"))
    assert p.kind == "T-track fence lock"


def test_prose_name_after_a_count_keeps_a_word_that_is_also_a_verb(tmp_path):
    """'install 2 grease nipples p4728' names 'grease nipples' ('grease' is a verb elsewhere)."""
    p = one(write(tmp_path / "a.txt", "Assembly process for grease unit GU1\n\n"
                  "Fit nipples: install 2 grease nipples p4728 into the housing.\n"
                  "Fit seal: grease seal p12 and fit it.\n"))
    assert [(u.name, u.quantity) for u in p.steps[0].parts] == [("grease nipples", 2)]
    assert [u.name for u in p.steps[1].parts] == ["seal"]
