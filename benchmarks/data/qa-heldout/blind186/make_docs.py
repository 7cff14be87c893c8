"""Generate the Excel workbook of the blind186 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/evb8-routing.xlsx (openpyxl, one sheet, op codes 10-70, times in seconds).
The Markdown table (fmm4) and the numbered text (lva3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EVB8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load valve body", "Place the brass valve body in the valve nest.", "valve nest",
     "1 valve body p6788 (base)", 15, ""),
    (20, "Insert valve needle", "Push the valve needle into the body orifice.", "needle press",
     "1 valve needle p6789", 35, "10"),
    (30, "Fit bias spring", "Drop the bias spring over the needle stem.", "spring tweezers",
     "1 bias spring p6790", 25, "20"),
    (40, "Braze capillary tube", "Braze the capillary tube into the side port of the body.", "brazing torch",
     "1 capillary tube p6791", 60, "10"),
    (50, "Screw diaphragm head", "Set the diaphragm head on the body and drive in the four screws.", "torque driver",
     "1 diaphragm head p6792; 4 M5 screws p6786", 50, "30; 40"),
    (60, "Fit O-rings", "Roll the two O-rings into the outlet grooves.", "O-ring tool",
     "2 O-rings p6793", 20, "50"),
    (70, "Leak test", "Pressurise the block with helium and sniff for leaks.", "helium leak tester",
     "", 90, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "EVB8"
    ws.append(["Routing sheet: expansion valve block EVB8"])
    ws.append([])
    for row in EVB8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "evb8-routing.xlsx")
