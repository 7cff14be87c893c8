"""Generate the Excel workbook of the blind196 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/xgb3-routing.xlsx (openpyxl, title lines and one step table, times in seconds as numbers).
The Markdown table (hta7) and the numbered plain-text instruction (bln5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

XGB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (10, "Mount gear housing", "Clamp the extruder housing in the assembly fixture", "assembly fixture",
     "1 extruder housing p7470 (base)", 25, ""),
    (20, "Press drive bearings", "Press both ball bearings into the housing bores", "bearing press",
     "2 ball bearings p7471", 35, "10"),
    (30, "Fit drive gear", "Slide the drive gear onto the shaft and lock it with the grub screw", "hex key 1.5 mm",
     "1 drive gear p7472; 1 M3 grub screw p7463", 40, "20"),
    (40, "Install idler arm", "Set the idler arm on the housing and drive in the pivot pin", "pin punch",
     "1 idler arm p7474; 1 pivot pin p7475", 30, "10"),
    (50, "Set tension spring", "Put the tension spring on the idler arm and turn in the thumb screw", "spring hook",
     "1 tension spring p7476; 1 thumb screw p7477", 45, "30; 40"),
    (60, "Mount stepper motor", "Bolt the stepper motor to the housing with three screws", "torque wrench",
     "1 stepper motor p7478; 3 M3x8 screws p7468", 60, "50"),
    (70, "Feed test", "Feed a length of filament through and check the gear grips it", "filament gauge",
     "", 90, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Extruder gear block XGB3 - assembly routing"])
    ws.append(["Revision A, dual-bearing direct drive"])
    ws.append([])
    for row in XGB3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "xgb3-routing.xlsx")
