"""Generate the Word and Excel documents of the blind558 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/kpr6-work-instruction.docx (python-docx: heading, a note paragraph, Word list-numbered
work-instruction paragraphs, no times) and docs/rpw5-routing.xlsx (openpyxl: sheet `Routing`, merged
title row, op codes 10-70, `Time (s)` numbers, no predecessor column, so document order).
The Markdown table (kpt8) and the numbered plain text (rps2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KPR6_PARAS = [
    "Clamp baseplate: clamp the reverse baseplate in the truck jig, boss side up. Tool: truck jig. "
    "Part: 1 reverse baseplate p14650 (base).",
    "Press kingpin: press the solid kingpin into the baseplate boss from below. Tool: arbor press. "
    "Part: 1 solid kingpin p14651. After: 1.",
    "Insert pivot cup: push the pivot cup into the pivot socket. Tool: arbor press. "
    "Part: 1 pivot cup p14641. After: 1.",
    "Stack bottom bushing: put the bottom washer and the cone bushing on the kingpin. Tool: truck jig. "
    "Part: 1 bottom washer p14643, 1 cone bushing p14644. After: 2.",
    "Seat hanger: lower the reverse hanger onto the bushing and tap its pivot nose into the cup. "
    "Tool: rubber mallet. Part: 1 reverse hanger p14652. After: 3, 4.",
    "Cap with barrel bushing: place the barrel bushing and the top washer over the kingpin. Tool: truck jig. "
    "Part: 1 barrel bushing p14647, 1 top washer p14648. After: 5.",
    "Tighten kingpin nut: thread the kingpin nut on and tighten it to the set torque. Tool: torque wrench. "
    "Part: 1 kingpin nut p14649. After: 6.",
    "Check hanger play: rock the hanger and measure the gap between hanger and bushing seat. "
    "Tool: feeler gauge. After: 7.",
]

RPW5_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)")
RPW5_ROWS = [
    (10, "Cut wedge blank", "Saw the wedge blank from the riser stock to length.", "band saw",
     "1 wedge riser blank p14654 (base)", 35),
    (20, "Drill mounting holes", "Drill the four mounting holes square to the top face.", "drill press", "", 50),
    (30, "Countersink holes", "Countersink the holes on the top face for flat-head bolts.", "countersink", "", 40),
    (40, "Deburr edges", "Remove the burrs from the sawn edges and the holes.", "deburring tool", "", 25),
    (50, "Bond shock pad", "Glue the rubber shock pad to the underside of the wedge and roll it down.", "hand roller",
     "1 rubber shock pad p14655; 1 contact adhesive p14656", 60),
    (60, "Insert mounting bolts", "Put a mounting bolt through each hole.", "hex key", "4 mounting bolts p14657", 30),
    (70, "Bag and label", "Bag the wedge with its bolts and stick the size label on the bag.", "label printer",
     "1 poly bag p14658", 20),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Reverse kingpin assembly KPR6 — work instruction", level=1)
    doc.add_paragraph("Note: check the bushing durometer on the traveller before starting.")
    for text in KPR6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind558"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing: wedge riser pad RPW5"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:F1")
    ws.append(RPW5_HEADER)
    for c in ws[2]:
        c.font = Font(bold=True)
    for row in RPW5_ROWS:
        ws.append(row)
    for col, width in zip("ABCDEF", (6, 22, 60, 16, 48, 9)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "kpr6-work-instruction.docx")
    make_xlsx(DOCS / "rpw5-routing.xlsx")
