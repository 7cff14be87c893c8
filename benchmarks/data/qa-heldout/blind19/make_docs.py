"""Write the two binary documents of the blind19 held-out set into docs/ (needs openpyxl and fpdf2).

    ../../../../.venv/bin/python make_docs.py

docs/lgs4_routing.xlsx: the log splitter LGS4 routing workbook (a title row, Op codes 10-100,
standard times in minutes, predecessors as op codes, a second sheet with notes only).
docs/psh2-work-instruction.pdf: the pruning shear PSH2 work instruction as numbered text lines
(no times, no predecessors: the steps follow document order).
The Markdown table (bcx5-routing.md) and the CSV routing sheet (spk6-routing.csv) are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

LGS4_ROWS = [
    (10, "Mount beam", "Place the splitting beam on the assembly stand", "assembly stand",
     "1 splitting beam p3550 (base)", 1, None),
    (20, "Bolt foot plate", "Bolt the foot plate to the rear end of the beam", "open-end wrench",
     "1 foot plate p3551; 4 M10 bolts p3552", 2, "10"),
    (30, "Fit hydraulic cylinder", "Lift the hydraulic cylinder onto the beam and pin both ends", "hoist",
     "1 hydraulic cylinder p3553; 2 clevis pins p3554", 3, "10"),
    (40, "Install wedge", "Fit the splitting wedge to the cylinder rod end", "open-end wrench",
     "1 splitting wedge p3555", 1.5, "30"),
    (50, "Mount pump", "Mount the gear pump on the engine plate and couple it to the engine shaft", "open-end wrench",
     "1 gear pump p3556; 1 engine plate p3557", 2.5, "10"),
    (60, "Fit control valve", "Bolt the control valve to the cylinder block", "hex key",
     "1 control valve p3558; 4 M5 socket screws p3503", 1.5, "30, 50"),
    (70, "Connect hydraulic hoses", "Connect the pressure and return hoses between pump, valve and tank",
     "flare nut wrench", "2 hydraulic hoses p3559", 3, "60"),
    (80, "Attach wheels", "Push the wheels onto the axle stubs and fit the cotter pins", "hammer",
     "2 wheels p3560; 2 cotter pins p3561", 1, "20"),
    (90, "Fill hydraulic oil", "Fill the tank with hydraulic oil up to the mark and fit the filler cap",
     "oil dispenser", "1 oil filler cap p3562", 2, "70"),
    (100, "Pressure test", "Run the splitter through five strokes and check the system for leaks",
     "pressure test rig", None, 5, "40, 80, 90"),
]

PSH2_LINES = [
    "1. Place hook blade: lay the hook blade in the assembly jig, bevel side down. Tool: assembly jig. "
    "Part: 1 hook blade p3580.",
    "2. Fit upper blade: lay the upper blade over the hook blade and line up the pivot holes. Tool: assembly jig. "
    "Part: 1 upper blade p3581.",
    "3. Insert pivot bolt: push the pivot bolt through both blades and fit the spring washer. Tool: hex key. "
    "Part: 1 pivot bolt p3582, 1 spring washer p3583.",
    "4. Tighten pivot nut: screw on the pivot nut and set the blade play. Tool: hex key. Part: 1 pivot nut p3584.",
    "5. Press handle grips: press the two grips onto the handle arms. Tool: arbor press. Part: 2 handle grips p3585.",
    "6. Hook in spring: hook the volute spring between the two handles. Tool: spring pliers. "
    "Part: 1 volute spring p3586.",
    "7. Fit safety catch: clip the safety catch onto the upper handle and check that it locks. "
    "Part: 1 safety catch p3587.",
    "8. Final check: cut a test branch, oil the pivot and apply the batch label. Part: 1 batch label p3588.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Log splitter LGS4 (7 t, rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Predecessors"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in LGS4_ROWS:
        ws.append(list(r))
    for col, width in (("B", 26), ("C", 70), ("D", 20), ("E", 44)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Wear safety glasses when the hydraulic system is under pressure."
    wb.save(str(path))


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(orientation="L", format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: pruning shear PSH2", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 8)
    doc.cell(0, 6, "Note: wear cut-resistant gloves when handling the blades.", new_x="LMARGIN", new_y="NEXT")
    for line in PSH2_LINES:
        doc.cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "lgs4_routing.xlsx")
    pdf(DOCS / "psh2-work-instruction.pdf")
