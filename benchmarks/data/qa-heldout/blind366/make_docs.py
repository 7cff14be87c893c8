"""Generate the Excel and PDF documents of the blind366 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rhr3_routing.xlsx (openpyxl: a title row, a blank row, a routing table with op codes
10-80, numeric seconds and a Predecessors column) and docs/psn6-work-instruction.pdf (fpdf2: a
heading, a note line and a ruled step table with times in minutes).
The Markdown table (fsn2) and the numbered plain-text steps (dpn9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RHR3_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
RHR3_ROWS = [
    (10, "Mount rear shell", "Place the rear housing shell on the assembly fixture, hub facing up.",
     "assembly fixture", "1 rear housing shell p11440 (base)", 20, ""),
    (20, "Install spring cassette", "Drop the recoil spring cassette onto the hub and clip it in.",
     "spring winder", "1 recoil spring cassette p11441", 45, "10"),
    (30, "Press on drum", "Press the hose drum onto the hub axle over the spring cassette.",
     "arbor press", "1 hose drum p11442", 35, "20"),
    (40, "Fit guide arm", "Bolt the hose guide arm to the front of the housing with two screws.",
     "torque driver", "1 hose guide arm p11443; 2 M5 screws p11444", 30, "10"),
    (50, "Connect inlet swivel", "Screw the inlet swivel into the drum axle with its O-rings.",
     "torque wrench", "1 inlet swivel p11445; 2 O-rings p11446", 40, "30"),
    (60, "Close housing", "Put the front housing shell on and drive in the six screws.",
     "torque driver", "1 front housing shell p11447; 6 M5 screws p11444", 50, "40; 50"),
    (70, "Pre-tension spring", "Wind the drum against the spring and lock the ratchet.",
     "spring winder", "", 25, "60"),
    (80, "Retraction test", "Pressurise the reel, pull the hose out and check that it retracts and holds.",
     "leak test rig", "", 60, "70"),
]

PSN6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp pistol body", "Clamp the pistol body in the nozzle fixture", "nozzle fixture",
     "1 pistol body p11448 (base)", "0.5", ""),
    ("2", "Insert valve stem", "Push the valve stem with its two O-rings into the body bore", "O-ring pick",
     "1 valve stem p11449; 2 O-rings p11446", "1", "1"),
    ("3", "Fit trigger", "Set the trigger on the pivot and press the trigger pin through", "arbor press",
     "1 trigger p11450; 1 trigger pin p11451", "1.5", "2"),
    ("4", "Screw on spray head", "Screw the pattern spray head onto the nose of the body", "torque wrench",
     "1 spray head p11452", "1", "1"),
    ("5", "Fit hose connector", "Put the flat washer in and screw the hose connector into the grip end",
     "torque wrench", "1 hose connector p11453; 1 flat washer p11454", "0.5", "1"),
    ("6", "Snap grip cover", "Snap the rubber grip cover over the handle", "cover press",
     "1 grip cover p11455", "0.5", "3; 5"),
    ("7", "Spray test", "Connect water and check every spray pattern and the trigger shut-off", "leak test rig",
     "", "2", "4; 6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Retractable hose reel RHR3 (wall mount, rev. A)"])
    ws.merge_cells("A1:G1")
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    ws.append(list(RHR3_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in RHR3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 62, 18, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind366"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pistol spray nozzle PSN6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: wear safety glasses at this station.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 84, 30, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PSN6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rhr3_routing.xlsx")
    make_pdf(DOCS / "psn6-work-instruction.pdf")
