"""Write the binary documents of the blind488 held-out set into docs/ (needs python-docx and openpyxl).

    /work/wt/lead/.venv/bin/python make_docs.py

docs/bhl4-routing.xlsx: an Excel routing workbook for the bean hopper lid BHL4 (a title row, a note row,
op codes 10-70, times in seconds under a "Time (s)" header, predecessors by op code).
docs/cbc9-assembly.docx: a Word work instruction for the conical burr carrier CBC9, numbered paragraphs
(Word list numbering), no times, predecessors as "After:" fields.
The Markdown table (flat burr carrier FBC7) and the prose text (vented hopper lid VHL8) are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

BHL4_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
BHL4_ROWS = [
    (10, "Load lid shell", "Place the lid shell upside down in the lid fixture", "lid fixture",
     "1 lid shell p13491 (base)", 12, None),
    (20, "Insert gasket", "Roll the silicone gasket into the rim groove", "gasket roller",
     "1 silicone gasket p13490", 40, "10"),
    (30, "Press hinge pin", "Press the hinge pin through the hinge lugs of the shell", "hinge pin press",
     "1 hinge pin p13492", 18, "10"),
    (40, "Fit hinge bracket", "Fit the hinge bracket over the pin and drive in the two screws", "torque screwdriver",
     "1 hinge bracket p13493; 2 M3 countersunk screws p13480", 35, "30"),
    (50, "Snap lid knob", "Turn the lid over and snap the knob into the top boss", "lid fixture",
     "1 lid knob p13494", 10, "20, 40"),
    (60, "Leak check", "Close the lid on the test hopper and check the seal with the vacuum tester", "vacuum tester",
     None, 50, "50"),
    (70, "Bag lid", "Put the finished lid in a poly bag and seal it", "bag sealer",
     "1 poly bag p13495", 20, "60"),
]

CBC9_PARAS = [
    "Clamp carrier base: clamp the carrier base in the burr fixture. Tool: burr fixture. "
    "Part: 1 carrier base p13488 (base).",
    "Press thrust bearing: press the thrust bearing into the bore of the carrier base. Tool: arbor press. "
    "Part: 1 thrust bearing p13482. After: 1.",
    "Seat outer burr: set the outer cone burr into the carrier ring, teeth down. Tool: burr seating tool. "
    "Part: 1 outer cone burr p13499. After: 1.",
    "Screw outer burr: drive the four screws through the carrier ring into the outer burr. Tool: torque screwdriver. "
    "Part: 4 M3 countersunk screws p13480. After: 3.",
    "Mount inner burr: push the inner cone burr onto the bearing journal until it seats. Tool: burr seating tool. "
    "Part: 1 inner cone burr p13489. After: 2.",
    "Check runout: measure the runout of the inner burr against the outer burr. Tool: dial indicator. After: 4, 5.",
    "Set zero point: turn the carrier until the burrs touch and check the zero gap. Tool: feeler gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "BHL4"
    ws["A1"] = "Routing sheet: bean hopper lid BHL4"
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    ws.append(list(BHL4_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in BHL4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 60, 20, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Conical burr carrier CBC9 — assembly instruction", level=1)
    for text in CBC9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind488"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bhl4-routing.xlsx")
    make_docx(DOCS / "cbc9-assembly.docx")
