"""Generate the Excel and PDF documents of the blind552 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pdc6-routing.xlsx (openpyxl: a title row and a note row above the header, op codes 10-80,
numeric `Time (s)`, `Preceding ops`) and docs/dtb8-work-instruction.pdf (fpdf2: a title line and a
ruled step table with step numbers and an After column, no time column).
The Markdown table (twh4) and the prose text (brb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PDC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cylinder", "Place the cushion cylinder in the cylinder nest, open end up.", "cylinder nest",
     "1 cushion cylinder p14547 (base)", 15, ""),
    (20, "Grease bore", "Apply a thin film of damping grease inside the cylinder bore.", "grease dispenser",
     "", 20, "10"),
    (30, "Insert piston", "Slide the piston rod with its seal into the greased bore.", "seal cone",
     "1 piston rod p14548; 1 piston seal p14549", 35, "20"),
    (40, "Mount catch lever", "Clip the catch lever onto the pivot lug of the cylinder.", "snap pliers",
     "1 catch lever p14557", 25, "10"),
    (50, "Hook return spring", "Hook the return spring between the catch lever and the cylinder lug.", "spring hook",
     "1 return spring p14550", 30, "40"),
    (60, "Press end cap", "Press the end cap onto the open end of the cylinder to trap the piston.", "arbor press",
     "1 end cap p14551", 20, "30; 50"),
    (70, "Fix mounting plate", "Screw the mounting plate to the cylinder with the two M4 screws.", "torque screwdriver",
     "1 mounting plate p14552; 2 M4 countersunk screws p14546", 40, "60"),
    (80, "Stroke test", "Cycle the piston ten times on the stroke tester and check the closing force.",
     "stroke tester", "", 50, "70"),
]

DTB8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp trigger body", "Clamp the trigger block body in the block fixture", "block fixture",
     "1 trigger block body p14558 (base)", ""),
    ("2", "Insert trigger pin", "Push the trigger pin into the cross bore of the body", "pin punch",
     "1 trigger pin p14559", "1"),
    ("3", "Hook return spring", "Hook the return spring onto the spring post of the body", "spring hook",
     "1 return spring p14550", "1"),
    ("4", "Check pin travel", "Press the trigger pin down and check that it springs back", "push gauge", "", "2"),
    ("5", "Fasten block screws", "Drive the two M4 countersunk screws through the body into the rail adapter",
     "torque screwdriver", "2 M4 countersunk screws p14546", "3; 4"),
    ("6", "Label and bag", "Stick the batch label on the block and put it in the bag", "label printer", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "PDC6"
    ws.cell(row=1, column=1, value="Routing sheet: pneumatic door cushion PDC6").font = Font(bold=True, size=13)
    ws.cell(row=2, column=1, value="Note: keep the grease dispenser at 20-25 °C.")
    for r, row in enumerate(PDC6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 62, 20, 52, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: damper trigger block DTB8", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 34, 62, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DTB8_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pdc6-routing.xlsx")
    make_pdf(DOCS / "dtb8-work-instruction.pdf")
