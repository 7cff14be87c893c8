"""Generate the Excel document of the blind128 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ctb7-routing.xlsx (openpyxl: title lines above one step table, op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (cpf4) and the numbered text
(dci3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CTB7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load bracket plate", "Place the aluminium bracket plate in the bracket fixture.", "bracket fixture",
     "1 bracket plate p1360 (base)", 15, ""),
    (20, "Press threaded inserts", "Press the four threaded inserts into the plate holes.", "insert press",
     "4 threaded inserts p1361", 40, "10"),
    (30, "Mount main contactor", "Set the main contactor on the inserts and drive in its two screws.", "torque driver",
     "1 main contactor p1362; 2 M4 screws p1356", 55, "20"),
    (40, "Mount precharge relay", "Set the precharge relay beside the contactor and drive in its two screws.",
     "torque driver", "1 precharge relay p1363; 2 M3 screws p1364", 35, "20"),
    (50, "Fit busbar", "Lay the copper busbar across contactor and relay terminals and torque both nuts.",
     "torque wrench", "1 copper busbar p1365; 2 M6 nuts p1366", 50, "30; 40"),
    (60, "Snap insulation cover", "Snap the insulation cover over the busbar and terminals.", "cover press",
     "1 insulation cover p1367", 25, "50"),
    (70, "Apply warning label", "Print the high-voltage warning label and stick it on the cover.", "label printer",
     "1 HV warning label p1368", 15, "60"),
    (80, "Insulation test", "Run the insulation resistance test between busbar and plate.", "hipot tester",
     "", 90, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CTB7"
    ws.append(["Routing sheet: contactor bracket CTB7"])
    ws.append(["High-voltage junction box, main contactor and precharge relay on one plate."])
    ws.append([])
    for row in CTB7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ctb7-routing.xlsx")
