"""Generate the Excel and PDF documents of the blind99 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fhx4-routing.xlsx (openpyxl: a title row, a blank row, one step table with op codes
10-80, Time (s) as numbers, Predecessors naming op codes) and docs/dps6-work-instruction.pdf
(fpdf2: a heading and a ruled step table, step numbers, Time (min)).
The Markdown table (jkw2) and the prose document (bbk7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FHX4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp freehub shell", "Clamp the freehub shell in the soft-jaw vise, drive side up.", "soft-jaw vise",
     "1 freehub shell p8601 (base)", 20, ""),
    (20, "Press drive-side bearing", "Press a cartridge bearing into the drive-side bore of the shell.", "bearing press",
     "1 cartridge bearing p8602", 45, "10"),
    (30, "Press non-drive bearing", "Press the second cartridge bearing into the non-drive bore.", "bearing press",
     "1 cartridge bearing p8602", 45, "10"),
    (40, "Grease pawl seats", "Brush grease into the three pawl seats.", "grease brush",
     "1 bearing grease p8603", 30, "10"),
    (50, "Fit pawls and springs", "Set the three pawls with their leaf springs into the greased seats.", "pawl tweezers",
     "3 pawls p8604; 3 pawl springs p8605", 75, "40"),
    (60, "Insert axle sleeve", "Slide the inner axle sleeve through both bearings.", "alignment arbor",
     "1 axle sleeve p8606", 25, "20; 30"),
    (70, "Fit end cap seal", "Press the labyrinth seal onto the non-drive end.", "seal driver",
     "1 labyrinth seal p8607", 35, "50; 60"),
    (80, "Spin check", "Spin the body by hand and check the engagement clicks and the bearing play.", "dial indicator",
     "", 60, "70"),
]

DPS6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp lower tube", "Clamp the lower tube in the post fixture", "post fixture",
     "1 lower tube p8641 (base)", "0.5", ""),
    ("2", "Install cartridge", "Insert the air-oil cartridge into the lower tube", "cartridge inserter",
     "1 air-oil cartridge p8642", "2", "1"),
    ("3", "Fit keyed bushings", "Slide the two keyed bushings into the upper guide", "bushing driver",
     "2 keyed bushings p8643", "1.5", "1"),
    ("4", "Insert stanchion", "Slide the stanchion over the cartridge and through the bushings", "post fixture",
     "1 stanchion p8644", "1", "2; 3"),
    ("5", "Fit seal head", "Put threadlocker on the thread and screw the seal head onto the lower tube", "torque wrench",
     "1 seal head p8645; 1 threadlocker p8627", "1.5", "4"),
    ("6", "Mount saddle clamp", "Fit the saddle clamp head on the stanchion top and set both clamp bolts",
     "torque wrench", "1 saddle clamp head p8646; 2 clamp bolts p8647", "2", "4"),
    ("7", "Connect actuator cable", "Hook the actuator cable into the cartridge release and crimp the end cap",
     "cable crimper", "1 actuator cable p8648; 1 cable end cap p8649", "1", "5"),
    ("8", "Stroke test", "Cycle the post through its full travel five times and check the return speed",
     "stroke test rig", "", "2", "6; 7"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: freehub body FHX4"])
    ws.merge_cells(start_row=1, start_column=1, end_row=1, end_column=7)
    ws.append([])
    for row in FHX4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind99"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: dropper seatpost DPS6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 32, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DPS6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fhx4-routing.xlsx")
    make_pdf(DOCS / "dps6-work-instruction.pdf")
