"""Generate the Word and Excel documents of the blind408 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rsu2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/swj7-routing.xlsx (openpyxl, one sheet, op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (chf3) and the numbered plain-text
instruction (faf6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RSU2_PARAS = [
    "Mount housing: clamp the rotary housing in the vise fixture with the ports facing up. "
    "Tool: vise fixture. Part: 1 rotary housing p12151 (base).",
    "Press needle bearings: press both needle bearings into the housing bore. Tool: bearing press. "
    "Part: 2 needle bearings p12152.",
    "Fit lip seal: press the lip seal into the seal recess, lip facing the pressure side. Tool: seal press. "
    "Part: 1 lip seal p12153.",
    "Insert rotor: put the O-ring on the rotor and slide the rotor through the bearings. Tool: insertion bench. "
    "Part: 1 rotor p12154, 1 O-ring p12144.",
    "Tighten end cap: set the end cap on the housing and tighten the four cap screws crosswise. "
    "Tool: torque wrench. Part: 1 end cap p12155, 4 cap screws p12156.",
    "Rotation check: turn the rotor by hand and measure the breakaway torque. Tool: torque gauge.",
]

SWJ7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp swivel body", "Clamp the swivel body in the vise fixture.", "vise fixture",
     "1 swivel body p12145 (base)", 15, ""),
    (20, "Load bearing balls", "Load the steel balls into the ball race through the loading hole.", "ball loader",
     "24 steel balls p12146", 50, "10"),
    (30, "Screw in retaining plug", "Close the loading hole with the retaining plug.", "torque wrench",
     "1 retaining plug p12147", 30, "20"),
    (40, "Install shaft seal", "Press the shaft seal into the seal bore of the body.", "seal press",
     "1 shaft seal p12148", 35, "10"),
    (50, "Fit O-rings", "Roll the two O-rings into the grooves of the swivel stem.", "O-ring pick",
     "2 O-rings p12144", 25, "40"),
    (60, "Insert swivel stem", "Push the swivel stem into the body until it passes the balls.", "insertion bench",
     "1 swivel stem p12149", 40, "30; 50"),
    (70, "Fit snap ring", "Snap the snap ring into the groove behind the stem collar.", "snap ring pliers",
     "1 snap ring p12150", 20, "60"),
    (80, "Leak test", "Pressurise the joint, rotate it and check both seals for leaks.", "hydrostatic test bench",
     "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rotary swivel union RSU2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the seals in their bags until they are fitted.")
    for text in RSU2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind408"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SWJ7"
    ws.append(["Routing sheet: swivel joint SWJ7"])
    ws.append([])
    for row in SWJ7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rsu2-assembly.docx")
    make_xlsx(DOCS / "swj7-routing.xlsx")
