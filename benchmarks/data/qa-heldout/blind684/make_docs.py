"""Generate the Excel and PDF documents of the blind684 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/apb3-routing.xlsx (openpyxl, a title row, a note row and a step table with op codes 10-90,
times in seconds, predecessors by op code) and docs/spb6-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (gla7) and the numbered text (glr2) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

APB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp pivot block", "Clamp the die-cast pivot block in the pivot fixture.", "pivot fixture",
     "1 pivot block casting p16750 (base)", 15, ""),
    (20, "Press bronze bushing", "Press the bronze bushing into the main pivot bore.", "arbor press",
     "1 bronze bushing p16751", 35, "10"),
    (30, "Insert detent spring", "Drop the detent spring into the side bore.", "spring tweezers",
     "1 detent spring p16752", 20, "10"),
    (40, "Seat detent ball", "Set the detent ball on top of the spring.", "spring tweezers",
     "1 steel detent ball p16753", 15, "30"),
    (50, "Insert pivot pin", "Press the pivot pin through the bushing, holding the ball down.", "arbor press",
     "1 pivot pin p16754", 30, "20; 40"),
    (60, "Fit friction washers", "Slide a friction washer onto each end of the pivot pin.", "washer jig",
     "2 friction washers p16755", 25, "50"),
    (70, "Tighten lock nut", "Run the lock nut onto the pin and tighten it to torque.", "torque wrench",
     "1 M8 nylon lock nut p16756", 30, "60"),
    (80, "Grease pivot", "Grease the pivot faces through the lube hole.", "grease gun",
     "1 lithium grease p16745", 20, "70"),
    (90, "Swing test", "Swing the arm through its travel and count the detent clicks.", "swing test rig",
     "", 45, "80"),
]

SPB6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp swivel block", "Clamp the swivel block in the pivot fixture", "pivot fixture",
     "1 swivel block p16757 (base)", "0.5", ""),
    ("2", "Press swivel bearing", "Press the swivel bearing into the block bore", "arbor press",
     "1 swivel bearing p16758", "1", "1"),
    ("3", "Screw in index plunger", "Screw the index plunger into the side thread", "hex key",
     "1 index plunger p16759", "1.5", "2"),
    ("4", "Fit pivot shaft", "Push the pivot shaft through the swivel bearing", "shaft guide",
     "1 pivot shaft p16749", "1", "2"),
    ("5", "Tighten lock nut", "Run the lock nut onto the shaft and tighten it to torque", "torque wrench",
     "1 M8 nylon lock nut p16756", "0.5", "3; 4"),
    ("6", "Swivel test", "Turn the block through its index positions and check each one locks", "swing test rig",
     "", "2", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "APB3"
    ws.append(["Armrest pivot block APB3 - routing sheet"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Rev. C, line 4 armrest cell"])
    ws.append([])
    for row in APB3_ROWS:
        ws.append(list(row))
    for c in ws[4]:
        c.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 58, 18, 36, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: swivel armrest pivot block SPB6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 84, 30, 58, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SPB6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "apb3-routing.xlsx")
    make_pdf(DOCS / "spb6-work-instruction.pdf")
