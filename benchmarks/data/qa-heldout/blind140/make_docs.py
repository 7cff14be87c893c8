"""Generate the Excel document of the blind140 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcp8-routing.xlsx (openpyxl: a title line, then a routing table, op codes 10-80, times in seconds).
The Markdown table (vcm4) and the numbered plain-text instruction (gjw2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCP8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load tool plate", "Place the tool-side plate in the plate nest.", "plate nest",
     "1 tool plate p2060 (base)", 15, ""),
    (20, "Press locating pins", "Press the two locating pins into the pin holes.", "arbor press",
     "2 locating pins p2061", 30, "10"),
    (30, "Insert locking balls", "Place the six locking balls into the ball ring.", "ball loader",
     "6 locking balls p2062", 45, "20"),
    (40, "Mount signal module", "Screw the electrical signal module onto the side face.", "torque wrench",
     "1 signal module p2063; 4 M5 screws p2057", 50, "10"),
    (50, "Fit air seals", "Press the O-rings into the four air pass-through ports.", "O-ring pick",
     "4 O-rings p2064", 40, "10"),
    (60, "Snap cover ring", "Snap the cover ring over the ball ring.", "snap fixture",
     "1 cover ring p2065", 20, "30; 40; 50"),
    (70, "Laser-mark serial", "Laser-mark the serial number on the plate rim.", "laser marker",
     "", 25, "60"),
    (80, "Lock test", "Couple the plate to the master test plate, cycle lock and unlock, check the sensors.",
     "coupling test rig", "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: tool changer plate TCP8"])
    ws.append([])
    for row in TCP8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tcp8-routing.xlsx")
