"""Generate the Excel and PDF documents of the blind597 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dta8-routing.xlsx (openpyxl, a title row above a routing table with op codes 10-80,
times in seconds as numbers, preceding ops naming codes) and docs/krc3-work-instruction.pdf
(fpdf2, a heading, a note line and a ruled step table with an After column, no times).
The Markdown table (ksp12) and the numbered plain-text instruction (qda6, no predecessors:
document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DTA8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp adapter body", "Clamp the adapter body in the dropout fixture.", "dropout fixture",
     "1 adapter body p15310 (base)", 15, ""),
    (20, "Press axle sleeve", "Press the axle insert sleeve into the 12 mm axle bore.", "arbor press",
     "1 axle insert sleeve p15311", 35, "10"),
    (30, "Insert alignment pins", "Tap the two alignment pins into the inner face of the body.", "pin punch",
     "2 alignment pins p15314", 25, "10"),
    (40, "Seat axle nut", "Seat the threaded axle nut in the hex pocket behind the sleeve.", "nut setter",
     "1 threaded axle nut p15313", 20, "20"),
    (50, "Mount derailleur hanger", "Set the derailleur hanger on the pins and tighten the two M5 screws.",
     "torque wrench", "1 derailleur hanger p15312; 2 M5 socket screws p15304", 40, "30; 40"),
    (60, "Grease axle sleeve", "Brush a thin film of assembly grease inside the axle sleeve.", "grease brush",
     "1 assembly grease p15315", 15, "50"),
    (70, "Laser mark adapter", "Laser-mark the axle standard and the batch code on the outer face.", "laser marker",
     "", 30, "60"),
    (80, "Hanger alignment check", "Check the hanger alignment against the reference wheel plane.",
     "hanger alignment gauge", "", 45, "70"),
]

KRC3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load cartridge housing", "Load the cartridge housing in the cartridge nest, open end up.", "cartridge nest",
     "1 cartridge housing p15316 (base)", ""),
    ("2", "Grease housing bore", "Brush assembly grease into the housing bore.", "grease brush",
     "1 assembly grease p15315", "1"),
    ("3", "Insert compression spring", "Drop the compression spring into the greased bore.", "assembly tweezers",
     "1 compression spring p15317", "2"),
    ("4", "Fit detent ball", "Set the detent ball into the side hole of the housing.", "magnetic pick-up tool",
     "1 detent ball p15305", "1"),
    ("5", "Insert spring plunger", "Push the spring plunger into the housing against the spring and the ball.",
     "arbor press", "1 spring plunger p15318", "3; 4"),
    ("6", "Crimp end cap", "Crimp the end cap onto the open end of the housing.", "crimping tool",
     "1 end cap p15319", "5"),
    ("7", "Stroke test", "Push the plunger through its full stroke and check that it returns.", "stroke gauge",
     "", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Thru-axle dropout adapter DTA8"
    for r, row in enumerate(DTA8_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: kickstand return spring cartridge KRC3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: use only the approved assembly grease.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 44, 96, 36, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in KRC3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dta8-routing.xlsx")
    make_pdf(DOCS / "krc3-work-instruction.pdf")
