"""Generate the Excel and PDF documents of the blind379 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cec7-routing.xlsx (openpyxl: a title row, a note row, a blank row, one step table with op codes
10-80, times in seconds, a Preceding ops column) and docs/crc3-work-instruction.pdf (fpdf2: a heading and a
ruled step table with step numbers and an After column, no times).
The Markdown table (wrp4) and the numbered plain-text instruction (cip5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CEC7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
CEC7_ROWS = [
    (10, "Load clip body", "Place the moulded clip body in the clip fixture, nose up.", "clip fixture",
     "1 clip body p11668 (base)", 12, None),
    (20, "Insert locking springs", "Push the two locking springs into the side slots of the clip body.",
     "spring inserter", "2 locking springs p11669", 35, 10),
    (30, "Fit release button", "Press the release button onto the springs until it clicks.", "arbor press",
     "1 release button p11670", 20, 20),
    (40, "Crimp cable ferrule", "Crimp the ferrule onto the end of the lift cable.", "crimping tool",
     "1 cable ferrule p11671", 50, 10),
    (50, "Seat ferrule", "Insert the crimped ferrule into the clip nose and close the latch.", "clip fixture",
     "", 25, "30; 40"),
    (60, "Grease ferrule seat", "Dab grease on the ferrule seat inside the clip nose.", "grease dispenser",
     "1 lithium grease p11664", 15, 50),
    (70, "Pull test", "Pull the cable with 300 N and check that the clip holds.", "pull tester", "", 40, 60),
    (80, "Mark lot code", "Laser the lot code on the clip face.", "laser marker", "", 10, 70),
]

CRC3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load clip base", "Place the clip base in the clip fixture", "clip fixture",
     "1 clip base p11677 (base)", ""),
    ("2", "Insert spring tongue", "Push the spring tongue into the slot of the clip base", "spring inserter",
     "1 spring tongue p11678", "1"),
    ("3", "Hook locking spring", "Hook the locking spring over the tip of the spring tongue", "spring hook",
     "1 locking spring p11669", "2"),
    ("4", "Apply foam pad", "Peel the liner and roll the foam pad onto the underside of the base", "pressure roller",
     "1 foam pad p11679", "1"),
    ("5", "Close clip lid", "Fold the lid over the tongue and squeeze it shut", "closing pliers", "", "3; 4"),
    ("6", "Function check", "Open and close the clip three times on a test cable in the fixture", "clip fixture",
     "", "5"),
    ("7", "Apply inspection label", "Stick the inspection label on the clip lid", "label printer",
     "1 inspection label p11676", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "CEC7 routing"
    ws.append(["Routing sheet: cable end clip CEC7"])
    ws.append(["Note: check the crimp height gauge at every shift start."])
    ws.append([])
    ws.append(list(CEC7_HEADER))
    for row in CEC7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 66, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: cable retaining clip CRC3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 100, 32, 60, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in CRC3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cec7-routing.xlsx")
    make_pdf(DOCS / "crc3-work-instruction.pdf")
