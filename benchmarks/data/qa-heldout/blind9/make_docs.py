"""Write the two binary documents of the blind9 held-out set into docs/ (run from anywhere).

    ../../../../.venv/bin/python make_docs.py

docs/smx2_routing.xlsx  (openpyxl) - stand mixer SMX2: a merged title row, one step table,
                        times written as "25 s", "2 min", "1:30"; a Notes sheet without steps.
docs/sir6-work-instruction.pdf (fpdf2) - steam iron SIR6: a heading and numbered text lines
                        (Operation: description. Tool: ... Part: ... After: ...), no times.
The Markdown table (htr4-routing.md) and the CSV routing sheet (lbw3-routing.csv) are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

SMX2_ROWS = [
    (1, "Mount head housing", "Clamp the head housing upside down in the mixer fixture", "mixer fixture",
     "1 head housing p2741 (base)", "25 s", None),
    (2, "Install motor", "Set the AC motor into the head and bolt it down", "torque wrench",
     "1 AC motor p2742; 4 M5 bolts p2743", "2 min", "1"),
    (3, "Fit planetary gearbox", "Grease the planetary gearbox and slide it onto the motor shaft", "grease dispenser",
     "1 planetary gearbox p2744", "1:30", "2"),
    (4, "Mount speed control board", "Screw the speed control board to the bosses inside the head", "nut runner",
     "1 speed control board p2745; 2 M3 screws p2764", "50 s", "1"),
    (5, "Connect motor leads", "Plug the motor leads onto the board and tie them back", None,
     "1 cable tie p2747", "40 s", "2, 4"),
    (6, "Attach head cover", "Place the head cover and drive the four screws", "nut runner",
     "1 head cover p2748; 4 M3 screws p2764", "1 min", "3, 5"),
    (7, "Join head to pedestal", "Align the head on the pedestal and press in the hinge pin", "arbor press",
     "1 pedestal p2749; 1 hinge pin p2750", "45 s", "6"),
    (8, "Fit tilt lock lever", "Insert the tilt lock lever with its spring and secure it with the circlip",
     "circlip pliers", "1 tilt lock lever p2751; 1 lock spring p2752; 1 circlip p2753", "35 s", "7"),
    (9, "Mount bowl clamp plate", "Bolt the bowl clamp plate to the pedestal", "torque wrench",
     "1 bowl clamp plate p2754; 3 M5 bolts p2743", "55 s", "7"),
    (10, "Run-in test", "Lock the mixing bowl on the clamp plate and run every speed, listen for noise",
     "run-in test stand", "1 mixing bowl p2755", "3 min", "8, 9"),
]

SIR6_LINES = [
    "1. Place soleplate: lay the aluminium soleplate face down in the nest. Tool: soleplate nest. "
    "Part: 1 soleplate p2761 (base).",
    "2. Fit chamber seal: press the silicone seal onto the rim of the steam chamber. Tool: seal press. "
    "Part: 1 chamber seal p2762. After: 1.",
    "3. Mount thermostat: screw the thermostat onto the soleplate boss. Tool: electric screwdriver. "
    "Part: 1 thermostat p2763, 2 M3 screws p2764. After: 1.",
    "4. Install water tank: clip the water tank into the rear housing and push in the filler cap. "
    "Part: 1 water tank p2765, 1 filler cap p2766. After: 2.",
    "5. Connect power cord: pass the power cord through the strain relief and crimp it to the terminal block. "
    "Tool: crimping pliers. Part: 1 power cord p2767, 1 strain relief p2768. After: 3.",
    "6. Close rear cover: fit the rear cover over the tank and drive the screws. Tool: electric screwdriver. "
    "Part: 1 rear cover p2769, 3 M3 screws p2764. After: 4, 5.",
    "7. Fit temperature dial: press the temperature dial onto the thermostat shaft. "
    "Part: 1 temperature dial p2770. After: 6.",
    "8. Hi-pot test: apply the test voltage between the plug pins and the soleplate and check for breakdown. "
    "Tool: hi-pot tester. After: 7.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Stand mixer SMX2 (line 2, rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Step", "Operation", "Description", "Tool", "Parts", "Time", "Predecessors"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in SMX2_ROWS:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 26
    ws.column_dimensions["C"].width = 70
    ws.column_dimensions["E"].width = 50
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Line 2 notes: hearing protection during the run-in test."
    wb.save(path)


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: steam iron SIR6", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 10)
    for line in SIR6_LINES:
        doc.multi_cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
        doc.ln(1)
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "smx2_routing.xlsx")
    pdf(DOCS / "sir6-work-instruction.pdf")
