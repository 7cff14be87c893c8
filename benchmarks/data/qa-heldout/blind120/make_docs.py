"""Generate the Word and Excel documents of the blind120 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ldh2-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/dsc8-routing.xlsx (openpyxl, title line above a step table, op codes 10-60, seconds, no
predecessor column: the steps follow document order).
The Markdown table (tla4) and the numbered plain-text instruction (pcn5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LDH2_PARAS = [
    "Mount housing shell: place the aluminium housing shell in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 housing shell p1641 (base).",
    "Insert driver board: slide the LED driver board into the housing rails, components down. Tool: board gripper. "
    "Part: 1 driver board p1642. After: 1.",
    "Fit strain reliefs: snap the two cable strain reliefs into the housing ends. Tool: snap pliers. "
    "Part: 2 strain reliefs p1643. After: 1.",
    "Solder output leads: solder the output leads to the board pads. Tool: soldering iron. After: 2, 3.",
    "Fill potting compound: fill the housing with potting compound up to the mark. Tool: potting dispenser. "
    "Part: 1 potting compound p1644. After: 4.",
    "Close end caps: press both end caps on and drive in the four screws. Tool: cordless screwdriver. "
    "Part: 2 end caps p1645, 4 M3 screws p1635. After: 5.",
    "Insulation test: apply 1500 V between the leads and the housing. Tool: hi-pot tester. After: 6.",
]

DSC8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (10, "Place clip bracket", "Place the clip bracket in the bending jig", "bending jig",
     "1 clip bracket p1636 (base)", 12),
    (20, "Insert torsion spring", "Hook the torsion spring into the bracket eyes", "spring hook",
     "1 torsion spring p1637", 25),
    (30, "Press hinge rivet", "Press the hinge rivet through the bracket and the spring coil", "rivet press",
     "1 hinge rivet p1638", 18),
    (40, "Fit rubber pad", "Push the rubber pad onto the clip tip", "pad applicator",
     "1 rubber pad p1639", 10),
    (50, "Attach trim ring", "Screw the clip to the trim ring", "cordless screwdriver",
     "1 trim ring p1640; 1 M3 screw p1635", 35),
    (60, "Spring force check", "Measure the clip spring force on the gauge", "force gauge", "", 20),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("LED driver housing LDH2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear ESD gloves when handling the driver board.")
    for text in LDH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind120"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "DSC8"
    ws.append(["Downlight spring clip DSC8"])
    ws.append([])
    for row in DSC8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ldh2-assembly.docx")
    make_xlsx(DOCS / "dsc8-routing.xlsx")
