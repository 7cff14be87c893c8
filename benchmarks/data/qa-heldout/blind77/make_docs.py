"""Generate the Excel workbook of the blind77 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gpf2-routing.xlsx (openpyxl: a title line, then an Op-coded step table, times in seconds,
a Predecessors column). The Markdown table (sgb4) and the numbered plain text (ccl8) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GPF2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp finger body", "Clamp the finger body in the finger fixture", "finger fixture",
     "1 finger body p7211 (base)", 20, ""),
    (20, "Press guide bushings", "Press both guide bushings into the finger body", "arbor press",
     "2 guide bushings p7212", 35, "10"),
    (30, "Bond fingertip pad", "Apply adhesive and bond the fingertip pad to the finger face", "adhesive dispenser",
     "1 fingertip pad p7213; 1 adhesive cartridge p7214", 50, "10"),
    (40, "Insert jaw pin", "Drive the jaw pin through the guide bushings", "pin punch",
     "1 jaw pin p7215", 15, "20"),
    (50, "Mount force sensor", "Screw the force sensor to the finger body", "torque driver",
     "1 force sensor p7216; 2 M3 screws p7220", 40, "30, 40"),
    (60, "Route sensor cable", "Lay the sensor cable in the cable comb and fix it with two ties", "cable comb",
     "1 sensor cable p7217; 2 cable ties p7218", 30, "50"),
    (70, "Calibrate force sensor", "Load the fingertip with reference weights and store the calibration", "calibration rig",
     "", 60, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "GPF2"
    ws.append(["Routing sheet: gripper finger GPF2"])
    ws.append([])
    for row in GPF2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "gpf2-routing.xlsx")
