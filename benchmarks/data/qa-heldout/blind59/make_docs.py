"""Generate the Excel document of the blind59 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ffl6_routing.xlsx (openpyxl, a title row above a routing table with op codes 10-80,
times in seconds as numbers, a Preceding ops column). The Markdown table (dhm4) and the numbered
plain-text work instruction (srd2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FFL6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load filler housing", "Place the filler housing in the housing nest.", "housing nest",
     "1 filler housing p6021 (base)", 15, ""),
    (20, "Press hinge pin", "Set the flap door on the housing and press the hinge pin through both.", "pin press",
     "1 flap door p6022; 1 hinge pin p6023", 35, "10"),
    (30, "Fit torsion spring", "Hook the torsion spring over the hinge and load it.", "spring hook",
     "1 torsion spring p6024", 25, "20"),
    (40, "Snap push-push latch", "Snap the push-push latch into the housing pocket.", "snap fixture",
     "1 push-push latch p6025", 30, "10"),
    (50, "Connect drain hose", "Push the drain hose onto the housing spigot.", "hose pliers",
     "1 drain hose p6026", 20, "10"),
    (60, "Roll in seal ring", "Press the rubber seal ring around the filler opening.", "seal roller",
     "1 seal ring p6027", 40, "30; 40; 50"),
    (70, "Screw mounting bracket", "Fasten the mounting bracket to the housing with three screws.", "torque driver",
     "1 mounting bracket p6028; 3 M5 screws p6010", 45, "60"),
    (80, "Opening force test", "Measure the force needed to open the flap with the push-push latch.", "force gauge",
     "", 30, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "FFL6"
    ws.append(["Routing sheet: fuel filler flap FFL6"])
    ws.append([])
    for row in FFL6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ffl6_routing.xlsx")
