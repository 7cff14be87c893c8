"""Generate the Excel workbook of the blind155 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ttg8-routing.xlsx (openpyxl, title lines and a step table, op codes 10-80, times in seconds).
The Markdown table (css4) and the numbered text (sdr2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TTG8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load gear housing", "Place the gear housing in the housing nest", "housing nest",
     "1 gear housing p9210 (base)", 15, ""),
    (20, "Insert drive pinion", "Press the drive pinion into the housing bore", "pinion press",
     "1 drive pinion p9211", 35, "10"),
    (30, "Fit rack slide", "Engage the rack slide with the pinion teeth", "rack jig",
     "1 rack slide p9212", 30, "20"),
    (40, "Mount locking cam", "Rivet the locking cam to the housing flange", "riveting press",
     "1 locking cam p9213; 2 rivets p9204", 50, "10"),
    (50, "Grease gearing", "Apply gear grease to the pinion and rack", "grease dispenser",
     "1 gear grease p9214", 20, "30; 40"),
    (60, "Close cover", "Put the housing cover on and drive in the three screws", "torque driver",
     "1 housing cover p9215; 3 M4 countersunk screws p9206", 40, "50"),
    (70, "Press spindle bush", "Press the spindle bush into the cover for the handle square", "pinion press",
     "1 spindle bush p9216", 25, "60"),
    (80, "Function test", "Turn the handle through the tilt, turn and locked positions on the rig", "gear test rig",
     "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Tilt-turn gear box TTG8 — assembly routing"])
    ws.append(["Line W3, window hardware. Rev. C"])
    ws.append([])
    for row in TTG8_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind155"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ttg8-routing.xlsx")
