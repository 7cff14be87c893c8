"""Generate the Excel workbook of the blind235 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/svl6-routing.xlsx (openpyxl, title rows and one step table with an After column, no times).
The Markdown table (irc4) and the numbered plain text (ttm2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SVL6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    (1, "Load valve body", "Place the valve body in the valve nest, outlet facing left.", "valve nest",
     "1 valve body p1571 (base)", ""),
    (2, "Insert diaphragm", "Press the rubber diaphragm into the body seat.", "insertion press",
     "1 diaphragm p1572", "1"),
    (3, "Fit return spring", "Set the return spring on the diaphragm centre.", "spring tweezers",
     "1 return spring p1573", "2"),
    (4, "Seat O-rings", "Roll the two O-rings into the bonnet grooves.", "O-ring cone",
     "2 O-rings p1574", "1"),
    (5, "Mount bonnet", "Put the bonnet on the body and tighten the six housing screws crosswise.", "torque driver",
     "1 bonnet p1575; 6 housing screws p1570", "3; 4"),
    (6, "Screw in solenoid", "Screw the solenoid coil into the bonnet until it stops.", "coil wrench",
     "1 solenoid coil p1576", "5"),
    (7, "Leak test", "Pressurise the valve at 8 bar and check every joint for leaks.", "leak test rig", "", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: solenoid sprinkler valve SVL6"])
    ws.append(["1 inch in-line valve, 24 VAC coil"])
    ws.append([])
    for row in SVL6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "svl6-routing.xlsx")
