"""Generate the Excel document of the blind284 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gem7-routing.xlsx (openpyxl, a title row and a step table, op codes 10-70, times in seconds).
The Markdown table (crf4) and the numbered plain-text steps (hlf3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GEM7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Mount RA housing", "Clamp the RA housing in the mount fixture", "mount fixture",
     "1 RA housing p10087 (base)", 30, ""),
    (20, "Press RA bearings", "Press both tapered roller bearings into the RA housing", "bearing press",
     "2 tapered roller bearings p10088", 90, "10"),
    (30, "Insert RA worm", "Set the RA worm shaft in its cradle and mesh it with the worm wheel", "torque driver",
     "1 RA worm shaft p10089; 1 worm wheel p10091", 120, "20"),
    (40, "Fit latitude bolts", "Screw the two latitude adjustment bolts into the base", "hex key",
     "2 latitude bolts p10092", 45, "10"),
    (50, "Mount Dec axis", "Lower the declination axis onto the RA housing and bolt it down", "torque driver",
     "1 Dec axis assembly p10093; 4 M6 screws p10094", 150, "30; 40"),
    (60, "Attach counterweight shaft", "Screw the counterweight shaft into the Dec axis", "strap wrench",
     "1 counterweight shaft p10095", 40, "50"),
    (70, "Backlash test", "Drive both axes and measure the backlash", "dial gauge", "", 180, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["German equatorial mount GEM7 - assembly routing"])
    ws.append([])
    for row in GEM7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "gem7-routing.xlsx")
