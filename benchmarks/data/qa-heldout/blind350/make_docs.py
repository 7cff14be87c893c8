"""Generate the Excel and PDF documents of the blind350 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rcd6-routing.xlsx (openpyxl, a title row above an op-coded step table, times in seconds) and
docs/cds9-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (sct5) and the numbered plain-text instruction (tct4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RCD6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load drum shell", "Place the drum shell in the drum fixture, open side down", "drum fixture",
     "1 drum shell p11192 (base)", 15, None),
    (20, "Press needle bearing", "Press the needle bearing into the hub bore of the drum", "bearing press",
     "1 needle bearing p11193", 40, "10"),
    (30, "Fit thrust washers", "Put one thrust washer on each side of the needle bearing", "washer tweezers",
     "2 thrust washers p11195", 20, "20"),
    (40, "Grease bearing", "Inject grease into the needle bearing through the hub", "grease gun",
     None, 25, "30"),
    (50, "Mount rim sprocket", "Slide the rim sprocket onto the drum splines", "sprocket mandrel",
     "1 rim sprocket p11194", 35, "10"),
    (60, "Install circlip", "Snap the retaining circlip into the spline groove to hold the rim", "circlip pliers",
     "1 retaining circlip p11185", 20, "50"),
    (70, "Balance drum", "Spin the drum on the balancer and drill off the heavy spot", "balancing machine",
     None, 90, "40; 60"),
    (80, "Check runout", "Measure the radial runout of the drum face", "runout gauge", None, 45, "70"),
]

CDS9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp drum hub", "Clamp the drum hub in the hub fixture, collar up", "hub fixture",
     "1 drum hub p11196 (base)", "0.5", ""),
    ("2", "Press needle bearing", "Press the needle bearing into the hub bore", "bearing press",
     "1 needle bearing p11193", "1", "1"),
    ("3", "Press spur sprocket", "Press the spur sprocket ring onto the hub collar", "bearing press",
     "1 spur sprocket ring p11197", "1.5", "1"),
    ("4", "Fit pump drive worm", "Engage the oil pump drive worm in the hub slots", "assembly pliers",
     "1 oil pump drive worm p11198", "0.5", "2"),
    ("5", "Fasten lock washer", "Lay the lock washer on the hub face and drive in the three screws",
     "torque driver", "1 lock washer p11199; 3 M5 screws p11186", "2", "3; 4"),
    ("6", "Check runout", "Spin the drum and measure the sprocket runout", "runout gauge", "", "1.5", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "RCD6"
    ws.append(["Routing sheet: rim sprocket clutch drum RCD6"])
    ws.append([])
    for row in RCD6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: spur sprocket clutch drum CDS9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in CDS9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rcd6-routing.xlsx")
    make_pdf(DOCS / "cds9-work-instruction.pdf")
