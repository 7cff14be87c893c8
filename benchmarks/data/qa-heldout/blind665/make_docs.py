"""Generate the Excel and PDF documents of the blind665 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/flp6-routing.xlsx (openpyxl, one sheet, a title line above the step table, op codes 10-70,
times in seconds as numbers) and docs/crb9-work-instruction.pdf (fpdf2, heading and a ruled step
table, times in minutes). The Markdown table (irb5) and the numbered text (qfp3) are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FLP6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp pin housing", "Clamp the lock pin housing in the bench vise", "bench vise",
     "1 pin housing p16453 (base)", 20, ""),
    (20, "Insert lock pin", "Slide the lock pin into the housing bore, chamfer first", "pin pusher",
     "1 lock pin p16454", 25, "10"),
    (30, "Fit compression spring", "Compress the spring and set it over the lock pin", "spring compressor",
     "1 compression spring p16455", 35, "20"),
    (40, "Install circlip", "Snap the circlip into the groove at the pin end", "circlip pliers",
     "1 circlip p16457", 30, "30"),
    (50, "Press guide bushing", "Press the guide bushing into the housing face", "arbor press",
     "1 guide bushing p16458", 40, "10"),
    (60, "Thread pull knob", "Thread the pull knob onto the pin and torque it", "torque wrench",
     "1 pull knob p16456", 30, "40; 50"),
    (70, "Function test", "Pull the knob and measure the spring return force", "spring scale", "", 45, "60"),
]

CRB9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Fix bracket casting", "Set the bracket casting on the locating pins of the fixture", "bracket fixture",
     "1 bracket casting p16448 (base)", "0.5", ""),
    ("2", "Press needle bearing", "Press the needle bearing into the side roller", "bearing press",
     "1 needle bearing p16449; 1 side roller p16450", "1", "1"),
    ("3", "Insert eccentric pin", "Insert the eccentric pin into the bracket cross hole", "pin driver",
     "1 eccentric pin p16451", "1.5", "1"),
    ("4", "Fit side roller", "Slide the side roller onto the eccentric pin", "soft-face mallet", "", "2", "2; 3"),
    ("5", "Bolt bracket to carriage", "Bolt the bracket to the fork carriage with four M12 bolts",
     "torque wrench", "4 M12 hex bolts p16445", "1", "4"),
    ("6", "Set roller clearance", "Turn the eccentric pin until the roller clearance is 0.5 mm", "feeler gauge",
     "", "2.5", "5"),
    ("7", "Grease side roller", "Screw in the grease nipple and fill the roller with grease", "grease gun",
     "1 grease nipple p16447", "0.5", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "FLP6"
    ws.append(["Routing sheet: fork lock pin FLP6"])
    ws.append([])
    for row in FLP6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: carriage roller bracket CRB9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 32, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in CRB9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "flp6-routing.xlsx")
    make_pdf(DOCS / "crb9-work-instruction.pdf")
