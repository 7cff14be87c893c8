"""Generate the Excel and PDF documents of the blind354 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sgh9-routing.xlsx (openpyxl: a title row, one step table with op codes 10-80, times in
seconds, a Preceding ops column) and docs/bjw7-work-instruction.pdf (fpdf2: a heading and a ruled
step table with step numbers, times in minutes and an After column).
The Markdown table (lgh5) and the numbered plain-text instruction (ctw3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SGH9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
SGH9_ROWS = [
    (10, "Mount group body", "Set the saturated group body on the boiler flange fixture.", "flange fixture",
     "1 saturated group body p11247 (base)", 30, None),
    (20, "Fit solenoid valve", "Mount the three-way solenoid valve on the group body and drive the two M4 screws.",
     "torque wrench", "1 three-way solenoid valve p11248; 2 M4 screws p11249", 60, 10),
    (30, "Install dispersion block", "Press the dispersion block into the group until it bottoms.", "arbor press",
     "1 dispersion block p11250", 50, 10),
    (40, "Press group gasket", "Press the group gasket into the groove under the group mouth.", "gasket press",
     "1 group gasket p11240", 35, 30),
    (50, "Fit shower screen", "Snap the shower screen into the gasket ring.", "screen installer",
     "1 shower screen p11241", 25, 40),
    (60, "Screw in temperature probe", "Screw the NTC probe into the probe well, hand-tight plus a quarter turn.",
     "open-end spanner", "1 NTC temperature probe p11251", 45, 20),
    (70, "Leak test", "Fill the group with water, pressurise it to 12 bar and hold for the test time.",
     "leak test rig", None, 120, "50; 60"),
    (80, "Flush group", "Run three flushes through the group and check the flow rate at the screen.", "flow meter",
     None, 90, 70),
]

BJW7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp ball joint", "Clamp the ball joint body in the joint fixture", "joint fixture",
     "1 ball joint body p11257 (base)", "0.5", ""),
    ("2", "Fit joint seals", "Seat the two joint seals in the ball socket", "O-ring pick",
     "2 joint seals p11259", "1", "1"),
    ("3", "Insert wand tube", "Push the steam wand tube through the ball and tighten the gland nut", "torque wrench",
     "1 steam wand tube p11258", "1.5", "2"),
    ("4", "Fix panel screws", "Set the joint on the machine panel plate and drive the two M4 screws", "torque wrench",
     "2 M4 screws p11249", "1", "1"),
    ("5", "Fit steam tip", "Put the tip O-ring on the tube end and screw on the steam tip", "tip spanner",
     "1 steam tip p11252; 1 tip O-ring p11253", "0.5", "3"),
    ("6", "Swivel leak check", "Open the steam, swivel the wand through its full range and watch the joint for leaks",
     "steam test rig", "", "2", "4; 5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SGH9 routing"
    ws.append(["Routing sheet: saturated group head SGH9"])
    ws.append(["Note: group bodies arrive pre-cleaned from the boiler line."])
    ws.append([])
    ws.append(list(SGH9_HEADER))
    for row in SGH9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 70, 18, 52, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: ball-joint steam wand BJW7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 90, 32, 70, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BJW7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sgh9-routing.xlsx")
    make_pdf(DOCS / "bjw7-work-instruction.pdf")
