"""Generate the Word and Excel documents of the blind554 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/bnc8-assembly.docx (python-docx: heading, a note, numbered paragraphs with After fields, no times)
and docs/sbk3-routing.xlsx (openpyxl: one sheet, two title lines, an op-coded step table, times in seconds).
The Markdown table (dnb5-routing.md) and the prose instruction (bhk4-assembly.txt) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BNC8_PARAS = [
    "Clamp body: clamp the bayonet nozzle body in the body fixture, inlet down. Tool: body fixture. "
    "Part: 1 bayonet body p14594 (base).",
    "Press check valve seat: press the check valve seat into the outlet bore. Tool: arbor press. "
    "Part: 1 check valve seat p14581. After: 1.",
    "Fit O-ring: roll the O-ring into the inlet groove. Tool: O-ring pick. "
    "Part: 1 EPDM O-ring p14583. After: 1.",
    "Insert strainer: drop the 50-mesh strainer onto the valve seat. Tool: strainer setter. "
    "Part: 1 mesh strainer p14595. After: 2.",
    "Insert nozzle tip: set the flat-fan tip on the strainer, fan slot parallel to the boom. Tool: tip alignment gauge. "
    "Part: 1 flat-fan tip p14596. After: 4.",
    "Lock bayonet cap: push the bayonet cap over the tip and turn it a quarter turn until it clicks. Tool: cap wrench. "
    "Part: 1 bayonet cap p14597. After: 3, 5.",
    "Leak test: pressurise the body to 3 bar and check the cap for drips. Tool: leak test bench. After: 6.",
]

SBK3_TITLE = ["Routing sheet: square-tube boom clamp SBK3", "Clamps a nozzle bracket to a 40 mm square boom tube."]
SBK3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place lower half", "Place the lower clamp half in the clamp fixture.", "clamp fixture",
     "1 lower clamp half p14587 (base)", 15, None),
    (20, "Insert carriage bolts", "Push the four carriage bolts through the lower half.", "bolt loading jig",
     "4 M8 carriage bolts p14588", 35, "10"),
    (30, "Fit rubber liner", "Press the rubber liner into the upper clamp half.", "liner roller",
     "1 rubber liner p14589; 1 upper clamp half p14590", 50, "10"),
    (40, "Join clamp halves", "Set the upper half over the bolts onto the lower half.", "clamp fixture",
     None, 30, "20; 30"),
    (50, "Run on lock nuts", "Run the four lock nuts onto the bolts.", "nut runner",
     "4 M8 lock nuts p14591", 40, "40"),
    (60, "Torque lock nuts", "Torque the four lock nuts crosswise to 25 Nm.", "torque wrench", None, 45, "50"),
    (70, "Attach nozzle bracket", "Screw the nozzle bracket to the upper half with the two screws.", "torque driver",
     "1 nozzle bracket p14592; 2 M6 screws p14593", 55, "40"),
    (80, "Stamp batch number", "Stamp the batch number on the lower half.", "marking stamp", None, 10, "60; 70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bayonet nozzle body BNC8 — work instruction", level=1)
    doc.add_paragraph("Note: keep the EPDM O-rings away from mineral grease.")
    for text in BNC8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind554"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SBK3"
    for line in SBK3_TITLE:
        ws.append([line])
    ws.append([])
    for row in SBK3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bnc8-assembly.docx")
    make_xlsx(DOCS / "sbk3-routing.xlsx")
