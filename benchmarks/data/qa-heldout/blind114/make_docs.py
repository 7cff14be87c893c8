"""Generate the Excel workbook of the blind114 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dpv2-routing.xlsx (openpyxl: a title line, a blank row, then a step table with
times in seconds as numbers and an After column). The Markdown table (fhh4) and the numbered
plain-text instruction (uvh3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DPV2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load valve body", "Place the PVDF valve body in the valve nest", "valve nest",
     "1 PVDF valve body p1860 (base)", 20, ""),
    (2, "Insert ball seat", "Press the ceramic ball seat into the suction side of the body", "arbor press",
     "1 ceramic ball seat p1861", 35, "1"),
    (3, "Drop check balls", "Drop the two ceramic check balls onto the seat", "ball tweezers",
     "2 ceramic check balls p1862", 15, "2"),
    (4, "Fit ball cage", "Push the ball cage over the check balls", "cage pusher",
     "1 ball cage p1863", 25, "3"),
    (5, "Insert O-rings", "Fit the O-rings on the suction and discharge connectors", "O-ring pick",
     "2 O-rings p1853", 30, "1"),
    (6, "Screw discharge connector", "Screw the discharge connector into the valve body", "torque wrench",
     "1 discharge connector p1864", 40, "5"),
    (7, "Screw suction connector", "Screw the suction connector into the valve body", "torque wrench",
     "1 suction connector p1865", 40, "4; 6"),
    (8, "Attach injection fitting", "Put the injection spring in the fitting and fix the fitting with the two M4 screws",
     "screwdriver", "1 injection fitting p1867; 1 injection spring p1866; 2 M4 screws p1875", 20, "7"),
    (9, "Leak test", "Run the valve on the test bench with water and check for drips", "leak test bench", "", 90, "8"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Dosing pump valve DPV2 — assembly routing"])
    ws.append([])
    for row in DPV2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 60, 18, 60, 9, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dpv2-routing.xlsx")
