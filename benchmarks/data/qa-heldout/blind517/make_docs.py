"""Generate the Excel and PDF documents of the blind517 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scb6-routing.xlsx (openpyxl, one sheet, a routing table with op codes and times in seconds) and
docs/qrc4-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (flk3) and the numbered plain-text instruction (fhc9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCB6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load clamp body", "Place the stem clamp body in the clamp nest.", "clamp nest",
     "1 clamp body p13967 (base)", 15, ""),
    (20, "Press bushing", "Press the bronze bushing into the clamp bore.", "arbor press",
     "1 bronze bushing p13968", 40, "10"),
    (30, "Insert clamp shim", "Lay the clamp shim into the bore against the bushing.", "feeler gauge",
     "1 clamp shim p13969", 25, "20"),
    (40, "Fit cam lever", "Set the cam lever into the lever fork of the body.", "assembly pliers",
     "1 cam lever p13970", 30, "10"),
    (50, "Insert lever pin", "Drive the lever pin through the fork and the cam lever.", "pin punch",
     "1 lever pin p13971", 35, "40"),
    (60, "Tighten clamp screws", "Drive in the four M5 screws crosswise to torque.", "torque driver",
     "4 M5 screws p13964", 60, "30; 50"),
    (70, "Fit safety clip", "Snap the safety clip over the cam lever.", "assembly pliers",
     "1 safety clip p13972", 20, "60"),
    (80, "Clamp force test", "Close the lever on the test tube and read the clamp force.", "force gauge",
     "", 45, "70"),
]

QRC4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp split collar", "Clamp the split collar in the collar fixture", "collar fixture",
     "1 split collar p13978 (base)", "0.5", ""),
    ("2", "Press bushing", "Press the bronze bushing into the collar lug", "arbor press",
     "1 bronze bushing p13968", "1", "1"),
    ("3", "Thread tension nut", "Run the tension nut onto the collar bolt by hand", "nut runner",
     "1 tension nut p13979", "1.5", "1"),
    ("4", "Fit cam lever", "Hook the cam lever onto the bushing and the tension nut", "assembly pliers",
     "1 cam lever p13970", "0.5", "2; 3"),
    ("5", "Set clamp force", "Adjust the tension nut until the lever closes at nominal force", "force gauge",
     "", "2", "4"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Split stem clamp block SCB6 - routing sheet"])
    ws.append([])
    for row in SCB6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: cam-lock stem collar QRC4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in QRC4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scb6-routing.xlsx")
    make_pdf(DOCS / "qrc4-work-instruction.pdf")
