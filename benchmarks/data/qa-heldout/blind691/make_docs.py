"""Generate the Excel routing sheet of the blind691 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fch8-routing.xlsx (openpyxl: a title line, then a step table with op codes 10-80,
times in seconds as numbers, a Preceding ops column). The Markdown table (svh4) and the numbered
plain-text steps (slh2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FCH8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp handle grip", "Clamp the handle grip in the handle nest, hub up.", "handle nest",
     "1 handle grip p16870 (base)", 12, ""),
    (20, "Press stem adapter", "Press the brass stem adapter into the grip hub.", "arbor press",
     "1 stem adapter p16871", 28, "10"),
    (30, "Fit detent spring", "Set the detent spring into the pocket of the grip.", "spring tweezers",
     "1 detent spring p16872", 18, "10"),
    (40, "Drop detent ball", "Drop the detent ball onto the spring.", "spring tweezers",
     "1 detent ball p16873", 10, "30"),
    (50, "Fit stem O-ring", "Roll the O-ring onto the stem adapter.", "O-ring pick",
     "1 O-ring p16864", 15, "20"),
    (60, "Screw cover plate", "Put the cover plate over the detent pocket and drive in the two screws.",
     "torque driver", "1 cover plate p16874; 2 M3 screws p16867", 30, "40; 50"),
    (70, "Apply flow scale label", "Stick the flow scale label around the grip collar.", "label applicator",
     "1 flow scale label p16875", 20, "60"),
    (80, "Turn check", "Turn the handle through every detent position and check the click torque.",
     "torque gauge", "", 25, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Flow control handle FCH8 — assembly routing"
    ws["A2"] = "Rev. A, handle line 2"
    ws.append([])  # line 3 blank, the header on line 4
    for row in FCH8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fch8-routing.xlsx")
