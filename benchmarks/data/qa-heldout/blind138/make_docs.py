"""Generate the Excel document of the blind138 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/drl6-routing.xlsx (openpyxl, one sheet, title rows and a step table with op codes
10-70, no times). The Markdown table (cpk3) and the numbered text (mhc9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DRL6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Preceding ops"),
    (10, "Load lug casing", "Load the die-cast lug casing in the lug fixture", "lug fixture",
     "1 lug casing p2020 (base)", ""),
    (20, "Insert swivel nuts", "Drop a swivel nut into each end of the casing", "nut pliers",
     "2 swivel nuts p2021", "10"),
    (30, "Press nylon inserts", "Press a nylon insert behind each swivel nut", "arbor press",
     "2 nylon inserts p2022", "20"),
    (40, "Fit rubber gasket", "Lay the rubber gasket on the shell side of the casing", "gasket roller",
     "1 rubber gasket p2023", "10"),
    (50, "Bolt mounting plate", "Set the mounting plate under the gasket and drive in the two screws",
     "torque driver", "1 mounting plate p2024; 2 M3 screws p2017", "30; 40"),
    (60, "Press lug badge", "Press the chrome badge into the casing face", "badge press",
     "1 lug badge p2025", "50"),
    (70, "Thread check", "Run the tension rod thread gauge through both swivel nuts", "thread gauge", "", "60"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "DRL6"
    ws.append(["Routing sheet: snare drum lug DRL6"])
    ws.append(["Double-ended lug for 14 inch snare shells"])
    ws.append([])
    for row in DRL6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "drl6-routing.xlsx")
