"""Generate the Excel workbook of the blind72 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clu8-routing.xlsx (openpyxl: a title line, then a routing table with op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (mtd4) and the numbered plain-text
instruction (ith2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLU8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Seat handle shell", "Place the handle shell in the assembly fixture.", "assembly fixture",
     "1 handle shell p6921 (base)", 20, ""),
    (20, "Insert battery pack", "Press the Li-ion battery pack into the handle shell.", "battery press",
     "1 Li-ion battery pack p6922", 45, "10"),
    (30, "Solder charge contacts", "Solder the two charge contacts to the battery tabs.", "soldering iron",
     "2 charge contacts p6923", 90, "20"),
    (40, "Mount LED board", "Seat the LED driver board on the front standoffs.", "ESD tweezers",
     "1 LED driver board p6924", 60, "10"),
    (50, "Fit light guide", "Push the light guide rod with its O-ring into the nose bore.", "guide press",
     "1 light guide rod p6925; 1 O-ring p6926", 40, "40"),
    (60, "Close housing", "Put the nose cone on and drive in the four screws.", "torque driver",
     "1 nose cone p6927; 4 M2 screws p6905", 55, "30; 50"),
    (70, "Attach light shield", "Snap the orange light shield over the light guide.", "snap fixture",
     "1 orange light shield p6928", 15, "60"),
    (80, "Irradiance test", "Measure the light output at the guide tip with the radiometer.", "radiometer",
     "", 80, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: LED curing light CLU8"])
    ws.append([])
    for row in CLU8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "clu8-routing.xlsx")
