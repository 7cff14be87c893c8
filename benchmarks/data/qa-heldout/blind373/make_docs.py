"""Write the office documents of the blind373 held-out set into docs/ (needs openpyxl and python-docx).

    /work/wt/lead/.venv/bin/python make_docs.py

docs/lsh7-routing.xlsx: an Excel routing workbook for the leaf spring shackle LSH7 (a bold title row merged
over the table, op codes 10-80, times as numbers under a "Time (s)" header, predecessors by op code).
docs/lhb5-work-instruction.docx: a Word work instruction for the leaf spring hanger bracket LHB5, Word
list-numbered paragraphs, no times and no predecessors (steps follow document order).
The Markdown table (steering knuckle GKN3) and the numbered text (lift knuckle GLK6) are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

LSH7_ROWS = [
    (10, "Load outer side plate", "Lay the outer side plate in the shackle fixture, bolt holes up",
     "shackle fixture", "1 outer side plate p11569 (base)", 20, None),
    (20, "Press urethane bushings", "Press a urethane bushing into each spring eye of the shackle",
     "bushing press", "2 urethane bushings p11570", 35, "10"),
    (30, "Insert steel sleeves", "Push a steel sleeve through the centre of each bushing",
     "sleeve pin", "2 steel sleeves p11571", 25, "20"),
    (40, "Insert shackle bolts", "Pass both shackle bolts through the outer side plate",
     "alignment drift", "2 shackle bolts p11572", 30, "10"),
    (50, "Fit inner side plate", "Place the inner side plate over the bolt ends and close the fixture",
     "shackle fixture", "1 inner side plate p11573", 20, "30, 40"),
    (60, "Screw in grease nipples", "Screw a grease nipple into each shackle bolt head",
     "socket wrench", "2 grease nipples p11565", 25, "50"),
    (70, "Torque lock nuts", "Run the nylon lock nuts onto the bolts and tighten them to torque",
     "torque wrench", "2 nylon lock nuts p11574", 40, "50"),
    (80, "Check shackle swing", "Swing the shackle through its full arc and check it moves freely without play",
     "swing gauge", None, 30, "60, 70"),
]

LHB5_PARAS = [
    "Clamp hanger bracket: clamp the hanger bracket in the bracket fixture, eye horizontal. "
    "Tool: bracket fixture. Part: 1 hanger bracket p11575 (base).",
    "Press bushing halves: press the two urethane bushing halves into the bracket eye from both sides. "
    "Tool: arbor press. Part: 2 urethane bushings p11570.",
    "Insert steel sleeve: push the steel sleeve through the bushing halves. "
    "Tool: sleeve pin. Part: 1 steel sleeve p11571.",
    "Screw in grease nipple: screw the grease nipple into the bracket boss. "
    "Tool: socket wrench. Part: 1 grease nipple p11565.",
    "Fit hanger bolt: pass the hanger bolt through the sleeve and run on the lock nut. "
    "Tool: impact wrench. Part: 1 hanger bolt p11576, 1 nylon lock nut p11574.",
    "Grease bushing: pump grease into the nipple until it comes out at the bushing faces. Tool: grease gun.",
    "Stamp batch code: stamp the batch code on the bracket flange. Tool: marking stamp.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Leaf spring shackle LSH7"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in LSH7_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 26, 70, 20, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def word(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Leaf spring hanger bracket LHB5 - work instruction", level=1)
    doc.add_paragraph("Note: use only the urethane bushings from the sealed bag.")
    for text in LHB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind373"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "lsh7-routing.xlsx")
    word(DOCS / "lhb5-work-instruction.docx")
