"""Generate the Excel and PDF documents of the blind484 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/khp5-routing.xlsx (openpyxl: two title lines above a step table with op codes 10-70,
times in seconds as numbers, a Preceding ops column) and docs/ksv4-work-instruction.pdf (fpdf2:
a heading, a note line and a ruled step table with an After column and no time column).
The Markdown table (kfl2) and the numbered plain-text instruction (lhb6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KHP5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load pin blank", "Lay the steel pin blank in the V-block.", "V-block fixture",
     "1 pin blank p13430 (base)", 12, ""),
    (20, "Press nylon bushing", "Press the nylon bushing onto the pin shank.", "pin press",
     "1 nylon bushing p13431", 25, "10"),
    (30, "Knurl retaining end", "Roll a straight knurl on the retaining end of the pin.", "knurling tool",
     "", 35, "10"),
    (40, "Fit spring washers", "Slide the two spring washers over the bushing.", "assembly tweezers",
     "2 spring washers p13425", 18, "20"),
    (50, "Snap circlip", "Snap the circlip into the pin groove behind the washers.", "circlip pliers",
     "1 circlip p13432", 15, "30; 40"),
    (60, "Grease bearing zone", "Apply a bead of food-grade grease on the bearing zone.", "grease dispenser",
     "1 food-grade grease p13433", 20, "50"),
    (70, "Measure run-out", "Turn the pin between centres and read the run-out on the dial gauge.",
     "dial gauge", "", 40, "60"),
]

KSV4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load lid frame", "Place the lid frame in the lid nest", "lid nest fixture",
     "1 lid frame p13434 (base)", ""),
    ("2", "Insert steam valve", "Push the steam valve into the vent bore of the frame", "valve inserter",
     "1 steam valve p13435", "1"),
    ("3", "Press steam seal", "Press the steam seal into the frame groove", "seal press",
     "1 steam seal p13421", "1"),
    ("4", "Clip vent cap", "Clip the vent cap over the steam valve", "snap fixture",
     "1 vent cap p13436", "2"),
    ("5", "Mount handle grip", "Set the handle grip on the frame and drive in the two screws", "torque driver",
     "1 handle grip p13429; 2 tapping screws p13428", "3; 4"),
    ("6", "Steam leak test", "Pressurise the vent side and check the seal for leaks", "leak tester",
     "", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: steam vent lid KSV4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 7, "Note: check the seal press pressure at shift start.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 44, 90, 34, 70, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in KSV4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Kettle hinge pin KHP5"])
    ws.append(["Lid hinge pin with nylon bushing. Routing sheet, revision A."])
    ws.append([])
    for row in KHP5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "khp5-routing.xlsx")
    make_pdf(DOCS / "ksv4-work-instruction.pdf")
