"""Generate the Excel and PDF documents of the blind392 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lgb6_routing.xlsx (openpyxl: a title row, a note row, a step table with op codes
10-80, numeric seconds and a Predecessors column) and docs/lgb2-work-instruction.pdf (fpdf2:
a heading, a note line and a ruled step table, times in minutes).
The Markdown table (hub4) and the numbered plain-text instruction (hub8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LGB6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
LGB6_ROWS = [
    (10, "Load brace strip", "Lay the steel brace strip in the bending fixture against the stops.",
     "bending fixture", "1 steel brace strip p11891 (base)", 15, ""),
    (20, "Punch bolt holes", "Punch the two bolt holes at the leg end of the strip.", "hole punch", "", 35, "10"),
    (30, "Bend brace ends", "Bend both ends of the strip to 35 degrees on the press brake.", "press brake", "", 50, "10"),
    (40, "Deburr holes", "Deburr both punched holes on each side.", "deburring tool", "", 30, "20"),
    (50, "Fit rubber foot", "Push the rubber foot over the lower bent end.", "rubber mallet",
     "1 rubber foot p11892", 20, "30"),
    (60, "Bolt brace to leg", "Bolt the brace to the wheelbarrow leg through the punched holes.", "torque wrench",
     "2 M8 carriage bolts p11893; 2 M8 lock nuts p11894", 45, "40, 50"),
    (70, "Touch up paint", "Spray touch-up paint over the bolt heads and any scratched area.", "spray gun",
     "1 touch-up paint p11895", 40, "60"),
    (80, "Final inspection", "Check the bend angle and the hole spacing against the gauge.", "go/no-go gauge",
     "", 25, "70"),
]

LGB2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp upper arm", "Clamp the upper arm in the brace jig", "brace jig", "1 upper arm p11896 (base)", "0.5", ""),
    ("2", "Rivet hinge", "Join the lower arm to the upper arm with the hinge rivet", "rivet press",
     "1 lower arm p11897; 1 hinge rivet p11898", "1", "1"),
    ("3", "Insert spring pin", "Drive the spring pin into the lock hole of the hinge", "pin punch",
     "1 spring pin p11899", "0.5", "2"),
    ("4", "Drill mounting holes", "Drill the two mounting holes in the upper arm foot", "pillar drill", "", "1.5", "1"),
    ("5", "Bolt brace to frame", "Bolt the brace to the tray frame through the mounting holes", "torque wrench",
     "2 M8 carriage bolts p11893; 2 M8 lock nuts p11894", "2", "3; 4"),
    ("6", "Fold test", "Fold and unfold the brace five times in the brace jig and check that the pin locks",
     "brace jig", "", "1", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Wheelbarrow leg brace LGB6"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: galvanised strip, wear cut-resistant gloves."
    ws.append([])
    ws.append(list(LGB6_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in LGB6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 62, 18, 46, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind392"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: folding leg brace LGB2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: check the rivet press die before the first part of the shift.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 38, 82, 30, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LGB2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lgb6_routing.xlsx")
    make_pdf(DOCS / "lgb2-work-instruction.pdf")
