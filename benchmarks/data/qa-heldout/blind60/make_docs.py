"""Generate the Excel and PDF documents of the blind60 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sch8-routing.xlsx (openpyxl, one sheet, op codes 10-80, times in seconds as numbers) and
docs/lfs5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (drn4) and the numbered plain-text document (hag2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCH8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load hinge cup", "Place the hinge cup in the cup nest", "cup nest", "1 hinge cup p6121 (base)", 15, ""),
    (20, "Press damper cylinder", "Press the damper cylinder into the pocket of the cup", "clip press",
     "1 damper cylinder p6122", 25, "10"),
    (30, "Fit hinge arm", "Set the hinge arm on the cup and line up the pivot holes", "arm fixture",
     "1 hinge arm p6123", 20, "10"),
    (40, "Insert pivot pins", "Push both pivot pins through cup and arm", "pin press", "2 pivot pins p6124", 30, "30"),
    (50, "Set closing spring", "Set the closing spring over the pivot and hook its legs behind the arm", "spring hook",
     "1 closing spring p6125", 35, "20; 40"),
    (60, "Click on mounting plate", "Click the mounting plate onto the arm and set two chipboard screws in its holes",
     "clip press", "1 mounting plate p6126; 2 chipboard screws p6110", 40, "50"),
    (70, "Preset overlay screw", "Turn the overlay adjusting screw to its middle position", "screwdriver",
     "1 adjusting screw p6128", 20, "60"),
    (80, "Closing test", "Close the hinge on the test rig and check the damping", "hinge test rig", "", 45, "70"),
]

LFS5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp stay housing", "Clamp the stay housing in the housing fixture", "housing fixture",
     "1 stay housing p6161 (base)", "0.5", ""),
    ("2", "Insert gas spring", "Push the gas spring into the housing guide", "spring press",
     "1 gas spring p6162", "1.5", "1"),
    ("3", "Hook lever arm", "Hook the lever arm onto the gas spring rod", "spring hook",
     "1 lever arm p6163", "1", "2"),
    ("4", "Rivet pivot bracket", "Rivet the pivot bracket to the housing", "rivet gun",
     "1 pivot bracket p6164; 2 steel rivets p6107", "2", "1"),
    ("5", "Fit brake pad", "Fit the friction brake pad into the bracket", "pad tweezers",
     "1 brake pad p6165", "0.5", "4"),
    ("6", "Pin arm to bracket", "Push the arm pin through the bracket and the lever arm", "pin press",
     "1 arm pin p6166", "1", "3; 5"),
    ("7", "Snap cover cap", "Snap the cover cap over the housing", "clip press", "1 cover cap p6167", "0.5", "6"),
    ("8", "Holding force check", "Open and close the stay on the force gauge and check it holds at every angle",
     "force gauge", "", "2", "7"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SCH8"
    ws.append(["Routing sheet: soft-close hinge SCH8"])
    ws.append([])
    for row in SCH8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: lift-up flap stay LFS5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LFS5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sch8-routing.xlsx")
    make_pdf(DOCS / "lfs5-work-instruction.pdf")
