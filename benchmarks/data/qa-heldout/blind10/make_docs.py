"""Write the binary documents of the blind10 held-out set into docs/ (needs openpyxl and fpdf2).

    ../../../../.venv/bin/python make_docs.py

docs/alt8_routing.xlsx: an Excel routing workbook for the alternator ALT8 (a merged title row, op codes
10-100, times written as '20 s', '1.5 min', '0:40', predecessors by op code, a notes sheet).
docs/opm9-work-instruction.pdf: a text PDF for the oil pump OPM9, a numbered work instruction without
times and without predecessors (steps follow document order).
The Markdown table (wiper motor WWM6) and the CSV routing sheet (fuel injector FIJ3) are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

ALT8_ROWS = [
    (10, "Mount drive-end bracket", "Place the drive-end bracket in the fixture, bearing seat up",
     "alternator fixture", "1 drive-end bracket p2841 (base)", "20 s", None),
    (20, "Press front bearing", "Press the ball bearing into the drive-end bracket and screw on the retainer plate",
     "bearing press", "1 ball bearing p2842; 1 retainer plate p2843", "40 s", "10"),
    (30, "Install rotor", "Lower the claw-pole rotor into the front bearing",
     "rotor gripper", "1 rotor p2844", "35 s", "20"),
    (40, "Fit stator", "Seat the stator winding in the rear bracket, leads towards the rectifier side",
     "stator nest", "1 stator p2845; 1 rear bracket p2846", "50 s", None),
    (50, "Mount rectifier", "Fasten the rectifier bridge to the rear bracket with three screws",
     "electric screwdriver", "1 rectifier bridge p2847; 3 M5 screws p2848", "1 min", "40"),
    (60, "Join brackets", "Bring the two brackets together and tighten the four through-bolts crosswise",
     "torque wrench", "4 M6 hex flange bolts p2850", "1.5 min", "30, 50"),
    (70, "Fit voltage regulator", "Fit the voltage regulator with its brush holder on the rear bracket",
     "electric screwdriver", "1 voltage regulator p2849", "0:40", "60"),
    (80, "Install pulley", "Key the pulley onto the shaft and tighten the pulley nut",
     "torque wrench", "1 pulley p2851; 1 pulley nut p2852", "45 s", "60"),
    (90, "Fit rear cover", "Snap the plastic rear cover over the regulator and rectifier",
     None, "1 rear cover p2853", "15 s", "70"),
    (100, "Output test", "Drive the alternator on the test bench and check the output current and voltage",
     "alternator test bench", None, "2 min", "80, 90"),
]

OPM9_LINES = [
    "1. Place pump housing: set the cast pump housing in the fixture, cover face up. Tool: pump fixture. "
    "Part: 1 pump housing p2861 (base).",
    "2. Insert drive shaft: push the drive shaft with the inner rotor into the housing bore. "
    "Part: 1 drive shaft p2862, 1 inner rotor p2863.",
    "3. Fit outer rotor: lay the outer rotor in the housing, punch mark up, and check the tip clearance. "
    "Tool: feeler gauge. Part: 1 outer rotor p2864.",
    "4. Install relief valve: insert the relief plunger and spring and close the bore with the plug. "
    "Tool: torque wrench. Part: 1 relief plunger p2865, 1 relief spring p2866, 1 screw plug p2867.",
    "5. Mount pump cover: place the gasket and the cover and tighten the four bolts. Tool: torque wrench. "
    "Part: 1 pump cover p2868, 1 cover gasket p2869, 4 M6 hex flange bolts p2850.",
    "6. Press drive gear: press the drive gear onto the free end of the shaft. Tool: hydraulic press. "
    "Part: 1 drive gear p2870.",
    "7. Rotation check: turn the shaft through two full turns and check that it runs freely. Tool: hand crank.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Alternator ALT8 (rev. D)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time", "Preceding ops"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in ALT8_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 26, 70, 22, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Line A2 notes: bearing seats must be free of grease before pressing."
    wb.save(str(path))


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(orientation="L", format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: oil pump OPM9", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 8)
    doc.cell(0, 6, "Note: oil all rotor faces with engine oil before assembly.", new_x="LMARGIN", new_y="NEXT")
    for line in OPM9_LINES:
        doc.cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "alt8_routing.xlsx")
    pdf(DOCS / "opm9-work-instruction.pdf")
