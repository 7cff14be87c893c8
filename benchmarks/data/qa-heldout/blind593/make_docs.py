"""Generate the Excel and PDF documents of the blind593 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bsi6-routing.xlsx (openpyxl: a title row, a step table with op codes 10-80, times in seconds,
a Preceding ops column and a Total row) and docs/sie2-work-instruction.pdf (fpdf2: a title line and a ruled
step table with step numbers and an After column, no times).
The Markdown table (rch3) and the prose text (qch9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BSI6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
BSI6_ROWS = [
    (10, "Load inlet body", "Put the brass inlet body in the vice, female thread up.", "soft-jaw vice",
     "1 inlet body p15227 (base)", 15, None),
    (20, "Fit spindle O-rings", "Roll both O-rings into the grooves of the swivel spindle.", "O-ring cone",
     "2 O-rings 18x2.5 p15229", 50, 10),
    (30, "Insert swivel spindle", "Grease the spindle and push it into the body bore.", "spindle press",
     "1 swivel spindle p15228", 35, 20),
    (40, "Screw hose connector", "Screw the hose connector into the side port of the body.", "torque driver",
     "1 hose connector p15232", 40, 10),
    (50, "Set circlip", "Snap the retaining circlip into the groove so the spindle cannot back out.", "circlip pliers",
     "1 retaining circlip p15231", 25, 30),
    (60, "Fit swivel nut", "Thread the swivel nut onto the spindle end and hand-tighten it.", "strap wrench",
     "1 swivel nut p15230", 45, "40; 50"),
    (70, "Leak test", "Pressurise the inlet to 6 bar and watch the gauge for 30 seconds.", "leak test rig",
     None, 120, 60),
    (80, "Cap inlet", "Push the dust cap onto the swivel nut.", "capping tool",
     "1 dust cap p15235", 10, 70),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Brass swivel inlet BSI6 — routing sheet"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    ws.append(list(BSI6_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in BSI6_ROWS:
        ws.append(list(row))
    ws.append([None, "Total", None, None, None, sum(r[5] for r in BSI6_ROWS), None])
    for col, width in zip("ABCDEFG", (6, 22, 62, 16, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


SIE2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp elbow body", "Clamp the elbow body in the elbow fixture, inlet up", "elbow fixture",
     "1 elbow body p15233 (base)", ""),
    ("2", "Fit inlet O-ring", "Fit the O-ring into the groove of the inlet", "O-ring cone",
     "1 O-ring 18x2.5 p15229", "1"),
    ("3", "Insert flow restrictor", "Push the flow restrictor into the outlet bore", "insertion pin",
     "1 flow restrictor p15234", "1"),
    ("4", "Secure circlip", "Snap the retaining circlip into the inlet above the O-ring", "circlip pliers",
     "1 retaining circlip p15231", "2"),
    ("5", "Fit dust cap", "Push the dust cap over the inlet", "capping tool",
     "1 dust cap p15235", "3; 4"),
    ("6", "Pressure test", "Pressure-test the elbow at 6 bar and check for drips", "leak test rig", "", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: swivel inlet elbow SIE2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 90, 34, 62, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SIE2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bsi6-routing.xlsx")
    make_pdf(DOCS / "sie2-work-instruction.pdf")
