"""Generate the Excel document of the blind446 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dbz38-routing.xlsx (openpyxl: a title row, a note row, then a step table with op codes
10-80, times in seconds, a Preceding ops column). The Markdown table (lhc27) and the numbered
plain-text instruction (dhs14) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DBZ38_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load bezel frame", "Place the bezel frame face down in the bezel nest.", "bezel nest",
     "1 bezel frame p12790 (base)", 15, ""),
    (20, "Apply adhesive tape", "Lay the double-sided adhesive tape along the inner frame edge.", "tape applicator",
     "1 adhesive tape strip p12791", 50, "10"),
    (30, "Insert webcam window", "Press the webcam window into the top cut-out until flush.", "window press",
     "1 webcam window p12792", 30, "10"),
    (40, "Fit light shield", "Stick the light shield foam behind the webcam window.", "ESD tweezers",
     "1 light shield foam p12793", 25, "30"),
    (50, "Install lid magnets", "Push the two lid magnets into the side pockets of the frame.", "magnet inserter",
     "2 lid magnets p12794", 40, "20"),
    (60, "Mount rubber bumpers", "Press the four rubber bumpers into the bottom edge.", "ESD tweezers",
     "4 rubber bumpers p12795", 35, "40; 50"),
    (70, "Screw cover bracket", "Fix the hinge cover bracket to the frame with two screws.", "torque driver",
     "1 hinge cover bracket p12796; 2 M2 screws p12785", 45, "60"),
    (80, "Final inspection", "Check gaps and flushness of the bezel on the light table.", "light table", "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "DBZ38"
    ws["A1"] = "Routing sheet: display bezel DBZ38"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Note: handle the frame by its edges only."
    for r, row in enumerate(DBZ38_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind446"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dbz38-routing.xlsx")
