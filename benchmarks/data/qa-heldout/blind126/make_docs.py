"""Generate the Excel document of the blind126 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ldm7-routing.xlsx (openpyxl, title rows and a routing table with op codes 10-80,
times in seconds, predecessors by op code). The Markdown table (lhq5) and the numbered plain
text (kmm6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LDM7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp mount body", "Clamp the copper mount body in the mount fixture, flange up.", "mount fixture",
     "1 copper mount body p1310 (base)", 20, ""),
    (20, "Apply thermal paste", "Dispense a thin bead of thermal paste into the diode bore.", "paste dispenser",
     "1 thermal paste p1311", 35, "10"),
    (30, "Press laser diode", "Press the TO-56 laser diode into the bore until the flange is flush.", "diode press",
     "1 TO-56 laser diode p1312", 40, "20"),
    (40, "Fit thermistor", "Place the NTC thermistor in the side pocket next to the bore.", "ESD tweezers",
     "1 NTC thermistor p1313", 30, "10"),
    (50, "Screw retaining ring", "Put the diode retaining ring on and drive in the two screws.", "torque driver",
     "1 diode retaining ring p1314; 2 M2 screws p1315", 45, "30; 40"),
    (60, "Solder diode leads", "Solder the diode and thermistor leads to the flex cable pads.", "soldering iron",
     "1 flex cable p1316", 90, "50"),
    (70, "Mount collimating lens", "Set the aspheric collimating lens in the lens tube at the front.", "lens tweezers",
     "1 aspheric lens p1317", 60, "60"),
    (80, "Power-on test", "Drive the diode at rated current and read the optical output power.", "laser power meter",
     "", 120, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: laser diode mount LDM7"])
    ws.append(["Rev. B, ESD area, cleanroom class ISO 7"])
    ws.append([])
    for row in LDM7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ldm7-routing.xlsx")
