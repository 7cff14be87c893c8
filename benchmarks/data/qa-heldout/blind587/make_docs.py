"""Generate the Word and Excel documents of the blind587 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsp8-assembly.docx (python-docx: a heading, a note and numbered paragraphs, no times and no
predecessors, so the steps follow document order) and docs/bjh6-routing.xlsx (openpyxl: a title, a note and
a step table with times in minutes and an After column).
The Markdown table (sjh4) and the numbered plain-text instruction (jsp3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSP8_PARAS = [
    "Mount saddle plate: clamp the cast saddle plate on the assembly fixture, pad face up. "
    "Tool: assembly fixture. Part: 1 saddle plate p15132 (base).",
    "Press swivel bushing: press the swivel bushing into the centre bore of the saddle plate. "
    "Tool: arbor press. Part: 1 swivel bushing p15133.",
    "Apply adhesive: spread a thin layer of bonding adhesive over the pad face of the plate. "
    "Tool: adhesive dispenser. Part: 1 bonding adhesive p15129.",
    "Lay rubber pad: lay the slotted rubber pad on the plate and line its lugs up with the plate notches. "
    "Tool: assembly fixture. Part: 1 slotted rubber pad p15134.",
    "Fit retaining clips: snap the three retaining clips over the edge of the pad. "
    "Tool: clip pliers. Part: 3 retaining clips p15135.",
    "Visual check: check that the pad lies flat and that every clip is engaged. Tool: feeler gauge.",
]

BJH6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Clamp housing tube", "Clamp the housing tube upright in the vice fixture", "vice fixture",
     "1 housing tube p15136 (base)", 0.5, None),
    (2, "Press drive nut", "Press the bronze drive nut into the top of the tube", "arbor press",
     "1 bronze drive nut p15137", 1, "1"),
    (3, "Seat thrust bearing", "Drop the thrust bearing onto the base seat of the tube", "bearing driver",
     "1 thrust bearing p15121", 0.75, "1"),
    (4, "Grease extension screw", "Grease the thread of the extension screw", "grease gun",
     "1 lithium grease p15122", 0.5, "1"),
    (5, "Run in extension screw", "Run the extension screw down through the drive nut onto the thrust bearing",
     "T-handle wrench", "1 extension screw p15138", 1.5, "2; 3; 4"),
    (6, "Bolt top flange", "Fit the top flange and tighten the four M6 cap screws crosswise", "torque wrench",
     "1 top flange p15131; 4 M6 cap screws p15126", 1.25, "5"),
    (7, "Load test", "Load the screw to 2 t on the test press and check for creep", "load test press",
     None, 2, "6"),
    (8, "Fit dust cap", "Push the rubber dust cap over the top flange", "cap pusher",
     "1 dust cap p15139", 0.5, "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Trolley jack saddle pad TSP8 — assembly instruction", level=1)
    doc.add_paragraph("Note: let the adhesive film tack up before the pad is laid on.")
    for text in TSP8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind587"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BJH6"
    ws["A1"] = "Bottle jack screw housing BJH6 — assembly routing"
    ws["A2"] = "Revision A. Mechanical screw bottle jack, 3 t."
    for r, row in enumerate(BJH6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 42, 11, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsp8-assembly.docx")
    make_xlsx(DOCS / "bjh6-routing.xlsx")
