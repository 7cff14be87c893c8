"""Generate the Excel workbook of the blind518 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bks5-routing.xlsx (openpyxl: a title row, a blank row, then the step table; times
as text with units, seconds and minutes mixed). The Markdown table (wha3, no times) and the
numbered plain-text instruction (rbb8, no predecessors: document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BKS5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    (1, "Clamp buckle frame", "Lay the buckle frame in the buckle fixture and close the clamp.",
     "buckle fixture", "1 buckle frame p13980 (base)", "20 s", None),
    (2, "Insert latch plate", "Press the latch plate into the frame slot until it clicks.",
     "latch press", "1 latch plate p13981", "35 s", "1"),
    (3, "Fit ejector spring", "Hook the ejector spring behind the latch plate.",
     "spring hook", "1 ejector spring p13982", "25 s", "2"),
    (4, "Rivet stalk cable", "Rivet the steel stalk cable to the frame tail with two rivets.",
     "riveting press", "1 steel stalk cable p13983; 2 rivets p13984", "1 min", "1"),
    (5, "Snap release button", "Snap the red release button onto the latch plate.",
     "snap fixture", "1 release button p13985", "30 s", "3; 4"),
    (6, "Close buckle housing", "Join the upper and lower housing halves and drive in the two housing screws.",
     "torque driver", "1 upper housing p13986; 1 lower housing p13987; 2 housing screws p13988", "1.5 min", "5"),
    (7, "Latch test", "Insert and release the test tongue ten times and record the release force.",
     "latch test rig", None, "2 min", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Stalk buckle BKS5 - assembly routing (rev. B)"])
    ws.append([])
    for row in BKS5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 60, 9, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bks5-routing.xlsx")
