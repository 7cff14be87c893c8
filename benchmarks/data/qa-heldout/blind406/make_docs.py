"""Generate the Excel workbook of the blind406 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hdk47-routing.xlsx (openpyxl: a title line, then a routing table with op codes 10-80,
times in seconds, preceding ops). The Markdown table (sax31) and the numbered plain-text
instruction (sat52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HDK47_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load hinge bracket", "Clamp the hinge bracket in the hinge fixture.", "hinge fixture",
     "1 hinge bracket p12128 (base)", 15, ""),
    (20, "Press pivot pins", "Set the hinge lever on the bracket and press both pivot pins through.", "arbor press",
     "1 hinge lever p12129; 2 pivot pins p12130", 40, "10"),
    (30, "Mount cable pulley", "Screw the cable pulley to the bracket stud plate.", "torque driver",
     "1 cable pulley p12134; 2 M4 screws p12127", 35, "10"),
    (40, "Hook counterbalance spring", "Hook the counterbalance spring into the spring anchor and onto the lever.",
     "spring hook", "1 counterbalance spring p12131; 1 spring anchor p12132", 30, "20"),
    (50, "Route cable", "Lay the cable over the pulley and crimp its end to the spring anchor.", "crimping pliers",
     "1 cable p12135", 50, "30; 40"),
    (60, "Fit damper", "Screw the damper to the hinge lever.", "torque driver",
     "1 damper p12133; 2 M4 screws p12127", 45, "50"),
    (70, "Grease pivots", "Grease both pivot pins and the pulley axle.", "grease gun", "", 20, "60"),
    (80, "Cycle test", "Open and close the hinge 20 times on the tester and record the closing force.",
     "hinge cycle tester", "", 120, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "HDK47"
    ws.append(["Counterbalance door hinge HDK47 — assembly routing"])
    ws.append(["Line 2, door module. Revision A."])
    ws.append([])
    for row in HDK47_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 60, 20, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hdk47-routing.xlsx")
