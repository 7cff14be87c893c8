"""Generate the Excel and PDF documents of the blind432 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/cfk17-routing.xlsx (openpyxl: a merged title row, a note row, op codes 10-80, times in
seconds as numbers, predecessors by op code) and docs/tfk9-work-instruction.pdf (fpdf2: a title line
and a ruled step table with step numbers and an After column, no time column).
The Markdown table (SWC24) and the numbered plain-text instruction (LSC58) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CFK17_ROWS = [
    (10, "Seat knob hub", "Place the knob hub in the knob fixture, flange down", "knob fixture",
     "1 knob hub p12547 (base)", 15, None),
    (20, "Grease spindle thread", "Apply a thin bead of focus grease along the spindle thread", "grease syringe",
     "1 focus grease p12548", 30, "10"),
    (30, "Turn in fine spindle", "Screw the fine spindle into the hub until it stops", "spindle driver",
     "1 fine spindle p12549", 40, "20"),
    (40, "Press friction washers", "Press the two friction washers into the recess of the hub", "washer press",
     "2 friction washers p12550", 25, "10"),
    (50, "Fit coarse knob", "Push the coarse knob over the hub onto the friction washers", "knob press",
     "1 coarse knob p12551", 35, "30; 40"),
    (60, "Tighten set screws", "Tighten the two set screws in the collar of the coarse knob", "hex key",
     "2 M3 set screws p12552", 20, "50"),
    (70, "Press fine knob", "Press the fine knob onto the outer end of the spindle", "knob press",
     "1 fine knob p12553", 30, "60"),
    (80, "Measure turning torque", "Turn both knobs through their full range and read the turning torque",
     "torque gauge", "", 60, "70"),
]

TFK9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp knob body", "Clamp the knob body in the knob fixture, thread up", "knob fixture",
     "1 knob body p12558 (base)", ""),
    ("2", "Grease tension thread", "Apply focus grease on the tension thread of the body", "grease syringe",
     "1 focus grease p12548", "1"),
    ("3", "Press bearing sleeve", "Press the bearing sleeve into the bore of the body", "arbor press",
     "1 bearing sleeve p12559", "1"),
    ("4", "Stack friction washers", "Lay the three friction washers on the shoulder of the sleeve",
     "washer tweezers", "3 friction washers p12550", "3"),
    ("5", "Screw on fine knob", "Screw the fine knob onto the tension thread until the washers are loaded",
     "pin spanner", "1 fine knob p12553", "2; 4"),
    ("6", "Lock set screw", "Tighten the set screw through the rim of the knob", "hex key",
     "1 M3 set screw p12552", "5"),
    ("7", "Check tension torque", "Turn the knob by hand on the gauge and read the tension torque",
     "torque gauge", "", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: coaxial focus knob CFK17"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws["A2"] = "Issued for the focus knob cell, line 3."
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"])
    for c in ws[4]:
        c.font = Font(bold=True)
    for r in CFK17_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 64, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: tension focus knob TFK9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 96, 32, 60, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TFK9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cfk17-routing.xlsx")
    make_pdf(DOCS / "tfk9-work-instruction.pdf")
