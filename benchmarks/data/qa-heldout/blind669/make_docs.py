"""Generate the Excel and PDF documents of the blind669 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/ftl7-routing.xlsx (openpyxl: a title row, a note row, then a step table with op codes 10-80,
times in seconds and a Preceding ops column) and docs/est3-work-instruction.pdf (fpdf2: a heading and a
ruled step table with an After column and no times).
The Markdown table (crk4) and the prose instruction (smb5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FTL7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load tuner body", "Place the tuner body in the lever nest.", "lever nest",
     "1 tuner body p16505 (base)", 15, ""),
    (20, "Press pivot pin", "Press the pivot pin through the body and the eye of the lever arm.", "pin press",
     "1 lever arm p16506; 1 pivot pin p16507", 35, "10"),
    (30, "Rivet pivot pin", "Peen both ends of the pivot pin so that it cannot walk out.", "riveting hammer",
     "", 25, "20"),
    (40, "Insert thumbscrew", "Run the knurled thumbscrew into the threaded bore of the body.", "torque screwdriver",
     "1 knurled thumbscrew p16508", 30, "10"),
    (50, "Fit string hook", "Hook the string hook into the lever tip and crimp it closed.", "crimping pliers",
     "1 string hook p16509", 40, "30; 40"),
    (60, "Fit clamp screw", "Put the two fibre washers on the clamp screw and start it in the body.", "torque screwdriver",
     "1 clamp screw p16510; 2 fibre washers p16511", 20, "50"),
    (70, "Function check", "Turn the thumbscrew through its full travel and check that the hook moves freely.",
     "travel gauge", "", 45, "60"),
    (80, "Bag and label", "Seal the lever in a poly bag with its lot label.", "bag sealer",
     "1 poly bag p16512", 10, "70"),
]

EST3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp lever body", "Clamp the E-string lever body in the lever nest", "lever nest",
     "1 lever body p16513 (base)", ""),
    ("2", "Press pivot pin", "Press the pivot pin through the lever body", "pin press", "1 pivot pin p16507", "1"),
    ("3", "Screw in adjuster", "Run the adjuster screw into the lever body", "torque screwdriver",
     "1 adjuster screw p16514", "2"),
    ("4", "Fit E-string hook", "Clip the E-string hook onto the lever tip and close it", "crimping pliers",
     "1 E-string hook p16515", "3"),
    ("5", "Add fibre washer", "Slip the fibre washer over the mounting stud", "washer tweezers",
     "1 fibre washer p16511", "4"),
    ("6", "Travel check", "Turn the adjuster through its range and check the lever travel", "travel gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "FTL7"
    ws.append(["Fine tuner lever FTL7 — assembly routing"])
    ws.append(["Note: nickel-plated parts, handle with cotton gloves."])
    for row in FTL7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: E-string fine tuner EST3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 36, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in EST3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ftl7-routing.xlsx")
    make_pdf(DOCS / "est3-work-instruction.pdf")
