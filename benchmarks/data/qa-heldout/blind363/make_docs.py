"""Generate the Excel and Word documents of the blind363 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cdb2-routing.xlsx (openpyxl: sheet "Routing", a title and a note row above an op-code
step table 10-70, times in seconds as numbers, "Preceding ops") and docs/atb5-assembly.docx
(python-docx: heading, a note paragraph, numbered "List Number" paragraphs, no times).
The Markdown table (mcp7) and the prose text (sbr9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CDB2_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
CDB2_ROWS = [
    (10, "Load bin body", "Place the bin body upside down in the bin nest.", "bin nest",
     "1 bin body p11408 (base)", 15, None),
    (20, "Hang bin flap", "Hang the bin flap on the hinge lugs at the bottom of the bin.", "flap jig",
     "1 bin flap p11409", 20, 10),
    (30, "Press hinge pin", "Press the flap hinge pin through the hinge lugs and the flap.", "arbor press",
     "1 flap hinge pin p11410", 25, 20),
    (40, "Fit release latch", "Set the latch spring in its pocket and snap the release latch over it.",
     "snap fixture", "1 latch spring p11411; 1 release latch p11412", 30, 10),
    (50, "Screw latch housing", "Drive the three screws through the latch housing into the bin body.",
     "pneumatic screwdriver", "3 M4 self-tapping screws p11404", 35, "30; 40"),
    (60, "Fit rim O-ring", "Stretch the O-ring into the groove of the bin rim.", "O-ring cone",
     "1 O-ring 40x2 p11407", 20, 50),
    (70, "Flap function check", "Close the flap, press the release latch and check that the flap drops open.",
     "latch force gauge", None, 40, 60),
]

ATB5_PARAS = [
    "Load brush roll core: clamp the brush roll core in the roll fixture. Tool: roll fixture. "
    "Part: 1 brush roll core p11413 (base).",
    "Insert bristle strips: slide the two bristle strips into the helical grooves of the core. "
    "Tool: strip inserter. Part: 2 bristle strips p11415. After: 1.",
    "Press bearings: press a ball bearing onto each journal of the core. Tool: arbor press. "
    "Part: 2 ball bearings p11414. After: 1.",
    "Fit idler end cap: push the idler end cap over the bearing at the plain end. Tool: arbor press. "
    "Part: 1 idler end cap p11417. After: 3.",
    "Mount detangling comb: lay the detangling comb along the roll and fix it with the two screws. "
    "Tool: pneumatic screwdriver. Part: 1 detangling comb p11416, 2 M4 self-tapping screws p11404. After: 2, 4.",
    "Balance check: spin the roll on the balancing stand and check the runout. Tool: balancing stand. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Cyclone dust bin CDB2 — assembly routing"])
    ws.append(["Note: check the hinge lugs for flash before loading."])
    ws.append(list(CDB2_HEADER))
    for row in CDB2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 22, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Anti-tangle brush roll ATB5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the bristle strips by their backing only.")
    for text in ATB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind363"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cdb2-routing.xlsx")
    make_docx(DOCS / "atb5-assembly.docx")
