"""Generate the Excel and PDF documents of the blind427 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hrj19-routing.xlsx (openpyxl: title and note rows above a step table with op codes
10-70, standard times in minutes as numbers, preceding ops) and docs/htj52-work-instruction.pdf
(fpdf2: heading and a ruled step table, no times). The Markdown table (dca27) and the numbered
plain-text instruction (arf63) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HRJ19_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Load knuckle housing", "Place the knuckle housing in the joint fixture, socket up.", "joint fixture",
     "1 knuckle housing p12468 (base)", 0.5, None),
    (20, "Press ball stud", "Press the ball stud into the socket of the housing.", "arbor press",
     "1 ball stud p12469", 0.75, "10"),
    (30, "Grease ball socket", "Fill the gap around the ball with joint grease.", "grease dispenser",
     None, 0.25, "20"),
    (40, "Insert clamp lever", "Put the clamp lever into the lever slot and secure it with the circlip.", "circlip pliers",
     "1 clamp lever p12470; 1 circlip p12471", 1, "10"),
    (50, "Mount clamp plate", "Set the clamp plate over the ball and fasten it with two socket head screws.", "torque driver",
     "1 clamp plate p12472; 2 M6 socket head screws p12460", 1.5, "30, 40"),
    (60, "Adjust clamp force", "Turn the adjusting screw until the lever closes with the specified force.", "hex key",
     None, 1, "50"),
    (70, "Articulation test", "Move the joint through its full angle with the lever open, then check that it holds "
     "a 50 N load with the lever closed.", "force gauge", None, 2, "60"),
]

HTJ52_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp hinge yoke", "Clamp the hinge yoke in the hinge fixture", "hinge fixture",
     "1 hinge yoke p12476 (base)", ""),
    ("2", "Fit friction washers", "Place a PTFE friction washer on each side of the yoke eye", "assembly tweezers",
     "2 PTFE friction washers p12461", "1"),
    ("3", "Insert hinge tongue", "Slide the hinge tongue between the two washers", "hinge fixture",
     "1 hinge tongue p12477", "2"),
    ("4", "Stack disc springs", "Grease the four disc springs and stack them on the bolt side of the yoke",
     "grease dispenser", "4 disc springs p12478", "1"),
    ("5", "Tighten hinge bolt", "Put the hinge bolt through yoke, tongue and spring stack and tighten it to 6 N m",
     "torque driver", "1 hinge bolt p12479", "3; 4"),
    ("6", "Friction check", "Turn the tongue and read the holding torque of the hinge", "torque gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: headrest knuckle joint HRJ19"
    ws["A2"] = "Standard times in minutes. Joint grease per spec G-12."
    for r, row in enumerate(HRJ19_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 44, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind427"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: headrest friction hinge HTJ52", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 95, 34, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HTJ52_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hrj19-routing.xlsx")
    make_pdf(DOCS / "htj52-work-instruction.pdf")
