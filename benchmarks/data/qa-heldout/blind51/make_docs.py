"""Generate the Excel and Word documents of the blind51 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ptg8-routing.xlsx (openpyxl, one sheet, op codes 10-80, times in seconds) and
docs/dbh5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (sdc4) and the numbered plain-text instruction (tnh6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PTG8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load gearbox housing", "Place the cast gearbox housing on the assembly fixture", "assembly fixture",
     "1 gearbox housing p5421 (base)", 25, ""),
    (20, "Press input bearing", "Press the tapered roller bearing into the input bore", "bearing press",
     "1 input bearing p5422", 40, "10"),
    (30, "Insert input shaft", "Lower the input shaft with its bevel pinion into the input bearing", "shaft lifter",
     "1 input shaft p5423", 55, "20"),
    (40, "Install output shaft", "Fit the output shaft with the crown wheel into the cross bore", "shaft lifter",
     "1 output shaft p5424; 1 crown wheel p5425", 70, "10"),
    (50, "Shim backlash", "Set the bevel gear backlash with shims, measured with the dial gauge", "dial gauge",
     "3 adjustment shims p5426", 90, "30; 40"),
    (60, "Fit cover", "Lay the gasket, put the cover on and tighten the eight cover bolts", "torque wrench",
     "1 gearbox cover p5427; 1 cover gasket p5428; 8 M10 bolts p5404", 60, "50"),
    (70, "Fill oil", "Fill gear oil up to the level plug", "oil dispenser", "1 gear oil charge p5429", 35, "60"),
    (80, "Run-in test", "Run the gearbox at 540 rpm for two minutes, check for noise and leaks", "gearbox test bench",
     "", 120, "70"),
]

DBH5_PARAS = [
    "Clamp drawbar beam: clamp the drawbar beam in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 drawbar beam p5441 (base).",
    "Press swivel bush: press the swivel bush into the pivot eye of the beam. Tool: bearing press. "
    "Part: 1 swivel bush p5442. After: 1.",
    "Insert pivot pin: drive the pivot pin through the bush and the frame bracket. Tool: soft-face hammer. "
    "Part: 1 pivot pin p5443. After: 2.",
    "Fit drawbar eye: bolt the drawbar eye to the beam end with four bolts. Tool: torque wrench. "
    "Part: 1 drawbar eye p5444, 4 M16 bolts p5445. After: 1.",
    "Secure pivot pin: push the linch pin through the cross hole of the pivot pin. Tool: pin pliers. "
    "Part: 1 linch pin p5446. After: 3.",
    "Lubricate swivel: screw in the grease nipple and pump grease until it shows at the bush. Tool: grease gun. "
    "Part: 1 grease nipple p5447. After: 4, 5.",
    "Load test: pull on the drawbar eye with the test cylinder at rated drawbar load. Tool: pull tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PTG8"
    ws.append(["Routing sheet: PTO gearbox PTG8"])
    ws.append(["Revision C, 540 rpm input, ratio 1:1.92"])
    ws.append([])
    for row in PTG8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Swivel drawbar DBH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: use the crane for the drawbar beam.")
    for text in DBH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind51"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ptg8-routing.xlsx")
    make_docx(DOCS / "dbh5-assembly.docx")
