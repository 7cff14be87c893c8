"""Generate the Excel document of the blind285 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/emc4-routing.xlsx (openpyxl, title rows and a step table, times in seconds and minutes mixed).
The CSV routing sheet (dcu3) and the numbered plain-text instruction (hmd2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EMC4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    (1, "Mount heatsink", "Place the aluminium heatsink in the controller fixture.", "controller fixture",
     "1 heatsink p10100 (base)", "30 s", ""),
    (2, "Fit power board", "Lay the thermal pad and the MOSFET power board on the heatsink.", "ESD tweezers",
     "1 thermal pad p10102; 1 power board p10101", "45 s", "1"),
    (3, "Screw power board", "Drive the six screws through the power board into the heatsink.", "torque driver",
     "6 M3 screws p10103", "1 min", "2"),
    (4, "Fit logic board", "Set the logic board on the standoffs of the heatsink.", "ESD tweezers",
     "1 logic board p10104", "40 s", "1"),
    (5, "Solder phase wires", "Solder the three motor phase wires to the power board.", "soldering iron",
     "3 phase wires p10105", "2 min", "3; 4"),
    (6, "Close housing", "Put the housing cover on and drive in the four cover screws.", "torque driver",
     "1 housing cover p10106; 4 M2 screws p10107", "50 s", "5"),
    (7, "Run test", "Run the controller with a hub motor on the motor test bench.", "motor test bench", "", "3 min", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Assembly routing: e-bike motor controller EMC4"])
    ws.append(["Revision B, 36 V / 20 A sine-wave controller. ESD area."])
    ws.append([])
    for row in EMC4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "emc4-routing.xlsx")
