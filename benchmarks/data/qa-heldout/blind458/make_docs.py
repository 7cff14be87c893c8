"""Generate the Excel and PDF documents of the blind458 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qmp4-routing.xlsx (openpyxl: a title row, a note row, then a step table with op codes
10-80, times in seconds and a Preceding ops column) and docs/qtp9-work-instruction.pdf (fpdf2: a
heading and a ruled step table with step numbers and an After column, no times).
The Markdown table (frg7) and the numbered plain-text instruction (vsf2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QMP4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load plate body", "Place the master plate body in the plate nest, robot flange side down.",
     "plate nest", "1 master plate body p12987 (base)", 20, None),
    (20, "Insert locking piston", "Grease the two O-rings and push the locking piston into the central bore.",
     "piston mandrel", "1 locking piston p12988; 2 O-rings p12989", 55, 10),
    (30, "Load locking balls", "Drop one locking ball into each of the six cage holes.",
     "ball feeder", "6 locking balls p12990", 40, 20),
    (40, "Press dowel pins", "Press the two alignment dowel pins into the coupling face.",
     "arbor press", "2 dowel pins p12991", 35, 10),
    (50, "Fit air fittings", "Screw the push-in fittings into the lock and unlock ports.",
     "open-end wrench", "2 push-in fittings p12992", 30, 10),
    (60, "Mount cover ring", "Set the cover ring over the ball cage and drive in the six screws.",
     "torque driver", "1 cover ring p12993; 6 M4 socket screws p12986", 60, "30; 40"),
    (70, "Leak test", "Pressurise the lock and unlock ports to 6 bar and check the pressure decay.",
     "leak tester", None, 90, "50; 60"),
    (80, "Engrave serial number", "Laser-mark the serial number on the plate rim.",
     "laser marker", None, 25, 70),
]

QTP9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp plate body", "Clamp the tool plate body in the plate nest, coupling face up", "plate nest",
     "1 tool plate body p12997 (base)", ""),
    ("2", "Press locking ring", "Press the hardened locking ring into the coupling bore", "arbor press",
     "1 locking ring p12998", "1"),
    ("3", "Set locating pins", "Press the two dowel pins into the locating holes of the face", "arbor press",
     "2 dowel pins p12991", "1"),
    ("4", "Grease ball track", "Brush a thin film of grease on the ball track of the locking ring", "grease brush",
     "", "2"),
    ("5", "Mount adapter flange", "Bolt the ISO adapter flange to the tool side with four screws", "torque driver",
     "1 adapter flange p12999; 4 M4 socket screws p12986", "3; 4"),
    ("6", "Coupling check", "Couple the plate to a master plate and check that the locking engages", "coupling gauge",
     "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "QMP4"
    ws.append(["Quick-change master plate QMP4"])
    ws["A1"].font = Font(bold=True, size=14)
    ws.append(["Routing sheet, station R3. Torque values per drawing."])
    ws.append([])
    for row in QMP4_ROWS:
        ws.append(list(row))
    for cell in ws[4]:
        cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: quick-change tool plate QTP9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 30, 70, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in QTP9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "qmp4-routing.xlsx")
    make_pdf(DOCS / "qtp9-work-instruction.pdf")
