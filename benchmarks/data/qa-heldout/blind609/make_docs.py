"""Generate the Excel and PDF documents of the blind609 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tvw26-routing.xlsx (openpyxl, a title row, a note row and a step table with op codes
10-80, "Cycle time/s" and "Depends on" headers) and docs/hgf17-work-instruction.pdf (fpdf2, a
heading and a ruled step table with times in minutes and no predecessor column: document order).
The numbered text (tvr38) and the Markdown table (hgw52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TVW26_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Depends on"),
    (10, "Load valve body", "Place the rubber valve body in the stem fixture, mouth up", "stem fixture",
     "1 rubber valve body p15500 (base)", 12, None),
    (20, "Press in brass insert", "Press the brass stem insert into the rubber body until it bottoms", "insert press",
     "1 brass stem insert p15501", 35, "10"),
    (30, "Blow out stem bore", "Blow the swarf out of the stem bore with compressed air", "air gun",
     None, 8, "20"),
    (40, "Fit core seal", "Slide the rubber core seal onto the valve core", "seal pick",
     "1 valve core p15502; 1 core seal p15503", 20, "10"),
    (50, "Insert valve core", "Screw the valve core into the stem and seat it", "valve core tool",
     None, 25, "30; 40"),
    (60, "Leak test", "Pressurise the valve to 2.5 bar under water and watch for bubbles", "leak test tank",
     None, 60, "50"),
    (70, "Fit dust cap", "Screw the dust cap onto the stem mouth", "cap driver",
     "1 dust cap p15504", 10, "60"),
    (80, "Visual inspection", "Check the rubber body for cuts and the cap for seating", "inspection lamp",
     None, 15, "70"),
]

HGF17_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    ("1", "Load handle tube", "Load the aluminium handle tube in the grip fixture", "grip fixture",
     "1 aluminium handle tube p15514 (base)", "0.5"),
    ("2", "Clean tube end", "Wipe the tube end with cleaning solvent", "lint-free cloth",
     "1 cleaning solvent p15510", "1"),
    ("3", "Fit foam sleeve", "Expand the foam sleeve with compressed air and slide it over the tube", "air gun",
     "1 foam grip sleeve p15515", "2"),
    ("4", "Press end cap", "Press the end cap onto the tube end over the sleeve", "grip press",
     "1 end cap p15516", "0.5"),
    ("5", "Snap collar rings", "Snap a collar ring over each end of the foam sleeve", "snap pliers",
     "2 collar rings p15517", "0.5"),
    ("6", "Pull-off test", "Pull on the sleeve and check that it does not slip", "pull gauge", "", "1"),
    ("7", "Wrap grip label", "Print the grip label and wrap it around the sleeve", "label printer",
     "1 grip label p15518", "0.5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: snap-in tyre valve TVW26"])
    ws.append(["Note: use the 2.5 bar tank setting for this valve."])
    ws.append([])
    for row in TVW26_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind609"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: foam handle grip HGF17", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 34, 66, 18), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HGF17_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tvw26-routing.xlsx")
    make_pdf(DOCS / "hgf17-work-instruction.pdf")
