"""Write the two binary documents of the blind13 held-out set into docs/ (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/ctr4-routing.xlsx (openpyxl: a title row, one step table with Op codes 10-90, times in
seconds and a Predecessors column naming codes) and docs/spd7-work-instruction.pdf (fpdf2: a heading,
a note and a ruled step table with step numbers, times in s / min / m:ss and an After column).
The numbered work instruction (ESB3) and the Markdown routing (JBX6) in docs/ are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

CTR4_HEADER = ["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"]
CTR4_ROWS = [
    (10, "Place base housing", "Set the moulded base housing into the assembly fixture",
     "assembly fixture", "1 base housing p3101 (base)", 15, None),
    (20, "Insert fixed contacts", "Insert the three fixed contact bridges and start their terminal screws",
     "torque screwdriver", "3 fixed contacts p3102; 6 terminal screws p3103", 40, "10"),
    (30, "Fit magnet core", "Press the laminated magnet core into its seat in the base housing",
     "arbor press", "1 magnet core p3104", 25, "10"),
    (40, "Mount coil", "Slide the coil over the magnet core and solder the A1/A2 coil leads",
     "soldering iron", "1 coil p3105", 50, "30"),
    (50, "Insert contact carrier", "Lower the contact carrier with the moving contacts and the armature onto the coil",
     "assembly fixture", "1 contact carrier p3106; 1 armature p3107", 35, "20, 40"),
    (60, "Fit return springs", "Place the return springs between the armature and the magnet core",
     "tweezers", "2 return springs p3108", 20, "50"),
    (70, "Close top housing", "Put the top housing on and drive in the four housing screws",
     "torque screwdriver", "1 top housing p3109; 4 housing screws p3110", 45, "60"),
    (80, "Attach DIN rail clip", "Snap the DIN rail clip onto the back of the base housing",
     None, "1 DIN rail clip p3111", 10, "70"),
    (90, "Function test", "Energise the coil at rated voltage; check pick-up, drop-out and contact resistance",
     "contactor tester", None, 60, "70, 80"),
]

SPD7_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Duration", "After")
SPD7_ROWS = [
    ("1", "Prepare base element", "Place the base element in the assembly nest, terminals up", "assembly nest",
     "1 base element p3121 (base)", "20 s", ""),
    ("2", "Fit box terminals", "Insert the two box terminals and run down the clamp screws", "nutrunner",
     "2 box terminals p3122", "40 s", "1"),
    ("3", "Attach DIN rail clip", "Snap the DIN rail clip into the underside of the base element", "",
     "1 DIN rail clip p3111", "10 s", "1"),
    ("4", "Load varistor cartridge", "Place the varistor disc and the thermal disconnector into the cartridge housing",
     "cartridge jig", "1 varistor disc p3123; 1 thermal disconnector p3124; 1 cartridge housing p3125", "1.5 min", ""),
    ("5", "Solder disconnector lead", "Solder the thermal disconnector lead to the varistor tab", "soldering iron",
     "", "1 min", "4"),
    ("6", "Close cartridge", "Clip on the cartridge cover and press in the status window", "cartridge jig",
     "1 cartridge cover p3126; 1 status window p3127", "0:30", "5"),
    ("7", "Plug in cartridge", "Plug the closed cartridge into the base element until it latches", "",
     "", "15 s", "2, 3, 6"),
    ("8", "Leakage current test", "Apply the test voltage and check the leakage current against the limit",
     "surge tester", "", "2 min", "7"),
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Contactor CTR4 (rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(CTR4_HEADER)
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in CTR4_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 70, 20, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(path)


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(orientation="L", format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: surge protective device SPD7", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 9)
    doc.cell(0, 6, "Note: ESD wrist strap required while the cartridge is open.", new_x="LMARGIN", new_y="NEXT")
    doc.ln(2)
    with doc.table(col_widths=(10, 36, 78, 26, 70, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in (SPD7_HEADER, *SPD7_ROWS):
            r = table.row()
            for cell in row:
                r.cell(cell)
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "ctr4-routing.xlsx")
    pdf(DOCS / "spd7-work-instruction.pdf")
