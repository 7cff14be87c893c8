"""Generate the Excel and PDF documents of the blind710 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/irb3-routing.xlsx (openpyxl, a title row above a step table with op codes, times in
seconds) and docs/swr9-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (ibl7) and the numbered plain-text instruction (ltc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IRB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load bracket frame", "Place the wire bracket frame in the bracket nest", "bracket nest",
     "1 bracket frame p17188 (base)", 15, ""),
    (20, "Spot weld mounting tabs", "Spot weld the two mounting tabs to the frame ends", "spot welder",
     "2 mounting tabs p17189", 40, "10"),
    (30, "Clip heat shield", "Clip the aluminium heat shield onto the frame", "shield clip tool",
     "1 heat shield p17190", 30, "10"),
    (40, "Press silicone pads", "Roll the four silicone pads onto the heat shield", "pad roller",
     "4 silicone pads p17181", 45, "30"),
    (50, "Screw mounting plate", "Set the mounting plate over the tabs and drive in both screws", "torque driver",
     "1 mounting plate p17191; 2 M5 hex screws p17180", 50, "20; 40"),
    (60, "Load test", "Hang a 3 kg weight on the rest and check the deflection", "load gauge", "", 60, "50"),
]

SWR9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp rest plate", "Clamp the cast rest plate in the plate fixture", "plate fixture",
     "1 rest plate p17196 (base)", "0.5", ""),
    ("2", "Press swivel bushing", "Press the swivel bushing into the plate hub", "bushing press",
     "1 swivel bushing p17197", "1", "1"),
    ("3", "Apply silicone pads", "Roll the three silicone pads onto the plate face", "pad roller",
     "3 silicone pads p17181", "1.5", "1"),
    ("4", "Mount swivel arm", "Set the swivel arm on the bushing and tighten the arm bolt", "torque driver",
     "1 swivel arm p17198; 1 arm bolt p17199", "2", "2"),
    ("5", "Swivel check", "Turn the arm through its full travel and check it holds at each stop", "angle gauge",
     "", "1", "3; 4"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "IRB3"
    ws.append(["Routing sheet: iron rest bracket IRB3"])
    ws.append([])
    for row in IRB3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: swivel iron rest SWR9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SWR9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(str(cell))
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "irb3-routing.xlsx")
    make_pdf(DOCS / "swr9-work-instruction.pdf")
