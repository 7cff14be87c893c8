"""Generate the Excel document of the blind711 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hwq9-routing.xlsx (openpyxl: a title row, a note row, then the step table with op codes
10-70 and times in seconds). The Markdown table (fah4) and the numbered plain text (ahx7) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HWQ9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load weight shell", "Place the zinc weight shell half in the nest", "weight nest",
     "1 weight shell p17210 (base)", 15, ""),
    (20, "Insert ballast slug", "Press the steel ballast slug into the shell", "arbor press",
     "1 ballast slug p17211", 35, "10"),
    (30, "Fit rubber bumpers", "Push the two rubber bumpers into the shell ends", "bumper tool",
     "2 rubber bumpers p17212", 30, "20"),
    (40, "Place hinge clip", "Set the hose hinge clip into the shell groove", "clip pliers",
     "1 hinge clip p17213", 25, "10"),
    (50, "Close shell", "Lay the shell cover on and drive in the three screws", "torque driver",
     "1 weight shell cover p17214; 3 M3 screws p17215", 50, "30; 40"),
    (60, "Apply grip sleeve", "Slide the silicone grip sleeve over the closed shell", "sleeve expander",
     "1 grip sleeve p17216", 40, "50"),
    (70, "Hose fit check", "Clip the weight onto a test hose and check that it does not slide", "hose test rig",
     "", 45, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "HWQ9"
    ws.append(["Routing sheet: pull-down hose weight HWQ9"])
    ws.append(["Note: zinc shells come deburred from the die-casting cell."])
    ws.append([])
    for row in HWQ9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 52, 18, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hwq9-routing.xlsx")
