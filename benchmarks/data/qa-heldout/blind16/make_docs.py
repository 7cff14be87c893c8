"""Generate the Excel and PDF documents of the blind16 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/tdr3-routing.xlsx (openpyxl: a merged title row, op codes 10-100, times in a
"Time (min)" column, op-code predecessors) and docs/ech6-work-instruction.pdf (fpdf2: a heading and a
ruled step table, step numbers, times written as s / min / m:ss, no predecessors: document order).
The Markdown routing (bsp5) and the numbered work instruction (gct2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TDR3_HEADER = ["Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"]
TDR3_ROWS = [
    (10, "Place centre frame", "Set the carbon centre frame into the drone fixture, arms flat",
     "drone fixture", "1 centre frame p3420 (base)", 0.25, None),
    (20, "Mount motors", "Seat a brushless motor on each arm end and fix it with two screws",
     "precision screwdriver", "4 brushless motors p3421; 8 self-tapping screws p3403", 2, "10"),
    (30, "Fit flight controller", "Push the damping grommets into the frame and lay the flight controller on them",
     "ESD tweezers", "1 flight controller p3422; 4 damping grommets p3423", 1, "10"),
    (40, "Solder motor wires", "Solder the three wires of every motor to the ESC pads of the flight controller",
     "soldering iron", None, 1.5, "20, 30"),
    (50, "Install receiver", "Plug the 2.4 GHz receiver into the flight controller and route its antenna",
     "ESD tweezers", "1 radio receiver p3424", 0.5, "30"),
    (60, "Clip battery tray", "Clip the battery tray under the centre frame",
     "drone fixture", "1 battery tray p3425", 0.5, "10"),
    (70, "Close canopy", "Put the canopy over the electronics and secure it with four screws",
     "precision screwdriver", "1 canopy p3426; 4 self-tapping screws p3403", 0.75, "40, 50, 60"),
    (80, "Mount propellers", "Push the propellers on, two clockwise and two counter-clockwise, and lock them",
     "prop tool", "4 propellers p3427", 1, "70"),
    (90, "Fit prop guards", "Clip a propeller guard onto every arm", None, "4 prop guards p3428", 0.75, "80"),
    (100, "Flight test", "Bind to the test transmitter and hover for thirty seconds in the test cage",
     "test cage", None, 3, "90"),
]

ECH6_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Time")
ECH6_ROWS = [
    ("1", "Place lower case", "Put the lower case into the holding fixture, inlet opening to the left",
     "holding fixture", "1 lower case p3440 (base)", "10 s"),
    ("2", "Insert power board", "Lay the power board onto the four standoffs of the lower case",
     "board gripper", "1 power board p3441 (assembly)", "30 s"),
    ("3", "Solder mains inlet", "Solder the IEC mains inlet to the input pads of the power board",
     "soldering iron", "1 mains inlet p3442", "1 min"),
    ("4", "Attach heat sink", "Screw the heat sink onto the MOSFETs with the thermal pad in between",
     "torque screwdriver", "1 heat sink p3443; 1 thermal pad p3444; 2 M3 screws p3445", "0:45"),
    ("5", "Connect output cable", "Feed the output cable through the case wall and solder it to the output pads",
     "soldering iron", "1 output cable p3446", "1.5 min"),
    ("6", "Pot electronics", "Fill the case with potting compound up to the fill line and let it gel",
     "potting dispenser", "1 potting compound p3447", "2 min"),
    ("7", "Close case", "Snap the upper case on and fit the four case screws",
     "torque screwdriver", "1 upper case p3448; 4 M3 screws p3445", "40 s"),
    ("8", "Hi-pot test", "Run the high-voltage insulation test and the charge-current test",
     "hi-pot tester", "", "90 s"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Toy drone TDR3 (rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(TDR3_HEADER)
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in TDR3_ROWS:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 24
    ws.column_dimensions["C"].width = 70
    ws.column_dimensions["E"].width = 44
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Toy line 2: check the propeller direction marks before packing."
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: e-scooter charger ECH6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 92, 34, 70, 18), text_align="LEFT", first_row_as_headings=True) as table:
        for row in (ECH6_HEADER, *ECH6_ROWS):
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tdr3-routing.xlsx")
    make_pdf(DOCS / "ech6-work-instruction.pdf")
