"""Generate the Excel and PDF documents of the blind639 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ffk43-routing.xlsx (openpyxl: merged title row, a note row, op codes 10-80, Time (s) numbers,
Preceding ops by op code) and docs/vfk25-work-instruction.pdf (fpdf2: title line, ruled step table without
a time column). The Markdown table (psc29) and the prose text (lfc31) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FFK43_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
FFK43_ROWS = [
    (10, "Mount knob hub", "Set the knob hub on the spindle fixture, skirt down.", "spindle fixture",
     "1 knob hub p16010 (base)", 15, ""),
    (20, "Press bearing bush", "Press the bronze bearing bush into the hub bore.", "arbor press",
     "1 bearing bush p16011", 35, "10"),
    (30, "Grease spindle thread", "Put a thin bead of focus grease on the fine spindle thread.", "grease syringe",
     "1 focus grease p16012", 20, "20"),
    (40, "Insert fine spindle", "Screw the fine spindle into the bearing bush until it bottoms.", "spindle driver",
     "1 fine spindle p16013", 40, "30"),
    (50, "Fit graduated ring", "Press the graduated scale ring onto the hub skirt, zero mark at the index.", "arbor press",
     "1 graduated scale ring p16014", 30, "10"),
    (60, "Fix knob cap", "Fit the knob cap over the spindle end and tighten the two set screws.", "torque screwdriver",
     "1 knob cap p16015; 2 M2 set screws p16016", 45, "40; 50"),
    (70, "Fit rubber grip", "Stretch the rubber grip ring over the knob cap.", "grip expander",
     "1 rubber grip ring p16017", 25, "60"),
    (80, "Running torque test", "Turn the knob on the torque tester and record the running torque.", "torque tester",
     "", 60, "70"),
]

VFK25_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp knob body", "Clamp the knob body in the spindle fixture", "spindle fixture",
     "1 knob body p16019 (base)", ""),
    ("2", "Press bearing bush", "Press the bearing bush into the knob body", "arbor press",
     "1 bearing bush p16011", "1"),
    ("3", "Apply vernier scale", "Roll the vernier scale foil around the knob skirt", "scale roller",
     "1 vernier scale foil p16018", "1"),
    ("4", "Grease spindle", "Grease the thread of the fine spindle", "grease syringe",
     "1 focus grease p16012", "2"),
    ("5", "Insert fine spindle", "Screw the fine spindle into the bearing bush", "spindle driver",
     "1 fine spindle p16013", "4"),
    ("6", "Fix knob cap", "Fit the knob cap and tighten both set screws", "torque screwdriver",
     "1 knob cap p16015; 2 M2 set screws p16016", "3; 5"),
    ("7", "Torque test", "Check the running torque on the torque tester", "torque tester", "", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: fine focus knob FFK43"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells(start_row=1, start_column=1, end_row=1, end_column=len(FFK43_HEADER))
    ws["A2"] = "Released for the focus knob cell, line 2."
    ws.append([])
    ws.append(list(FFK43_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in FFK43_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind639"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: vernier focus knob VFK25", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 88, 36, 70, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in VFK25_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ffk43-routing.xlsx")
    make_pdf(DOCS / "vfk25-work-instruction.pdf")
