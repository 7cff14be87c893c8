"""Generate the Excel and PDF documents of the blind537 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/htc8-routing.xlsx (openpyxl: a title cell above a step table with op codes 10-70,
times in seconds, a Preceding ops column) and docs/hmc4-work-instruction.pdf (fpdf2: a heading
and a ruled step table with step numbers, an After column and no times).
The Markdown table (tsh3) and the numbered plain-text instruction (ish6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HTC8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load coupling body", "Clamp the coupling body in the bench vice, tap side up.", "bench vice",
     "1 coupling body p14307 (base)", 15, ""),
    (20, "Fit O-ring", "Roll the O-ring into the inner groove of the tap side.", "O-ring pick",
     "1 EPDM O-ring p14300", 25, "10"),
    (30, "Screw in thread insert", "Screw the 3/4 inch thread insert into the body and torque it.", "torque wrench",
     "1 thread insert p14308", 40, "20"),
    (40, "Insert lock balls", "Put the four lock balls into the ball ports of the hose side.", "magnetic tweezers",
     "4 lock balls p14311", 45, "10"),
    (50, "Fit sleeve spring", "Place the sleeve spring on the body neck behind the ball ports.", "spring compressor",
     "1 sleeve spring p14309", 30, "40"),
    (60, "Mount locking sleeve", "Slide the locking sleeve over the spring and snap it behind the collar.",
     "snap fixture", "1 locking sleeve p14310", 35, "30; 50"),
    (70, "Leak test", "Pressurise the coupling to 6 bar and watch for leaks for 30 seconds.", "leak test bench",
     "", 60, "60"),
]

HMC4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp mender body", "Fix the mender body in the bench vice", "bench vice",
     "1 mender body p14317 (base)", ""),
    ("2", "Fit O-rings", "Roll one O-ring into the groove at each end of the body", "O-ring pick",
     "2 EPDM O-rings p14300", "1"),
    ("3", "Press in grip collets", "Press a grip collet into each end of the body", "arbor press",
     "2 grip collets p14318", "1"),
    ("4", "Start union nuts", "Thread both union nuts onto the body and snug them down", "strap wrench",
     "2 union nuts p14319", "2; 3"),
    ("5", "Pressure test", "Plug both ends and hold 8 bar on the leak test bench", "leak test bench", "", "4"),
    ("6", "Stamp and bag", "Stamp the batch code on the body and bag the mender", "batch stamp", "", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: hose tap coupling HTC8"
    for r, row in enumerate(HTC8_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 32, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: hose mender coupling HMC4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 34, 56, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HMC4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "htc8-routing.xlsx")
    make_pdf(DOCS / "hmc4-work-instruction.pdf")
