"""Generate the Excel workbook of the blind704 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bll37-routing.xlsx (openpyxl: a title line, a note line, then a step table with op codes
10-80, times in seconds and a Preceding ops column). The Markdown table (mbs52) and the numbered
plain-text work instruction (wws61) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BLL37_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load lever casting", "Place the lever casting in the lever fixture.", "lever fixture",
     "1 lever casting p17086 (base)", 15, ""),
    (20, "Press pivot bushing", "Press the bronze pivot bushing into the lever eye.", "arbor press",
     "1 pivot bushing p17087", 35, "10"),
    (30, "Insert detent ball", "Drop the detent ball into the detent bore.", "magnetic pick-up",
     "1 detent ball p17088", 20, "10"),
    (40, "Fit detent spring", "Set the detent spring on top of the ball.", "spring hook",
     "1 detent spring p17089", 25, "30"),
    (50, "Drive set screw", "Drive the set screw into the bore over the spring.", "hex driver",
     "1 set screw p17090", 30, "40"),
    (60, "Mount pivot shaft", "Push the pivot shaft through the bushing and lock it with the circlip.",
     "circlip pliers", "1 pivot shaft p17091; 1 circlip p17084", 40, "20; 50"),
    (70, "Fit lever knob", "Screw the plastic knob onto the end of the lever arm.", "torque wrench",
     "1 lever knob p17092", 20, "60"),
    (80, "Function check", "Move the lever up and down and check the detent clicks at both ends.",
     "lift test rig", "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "BLL37"
    ws["A1"] = "Routing sheet: bowl lift lever BLL37"
    ws["A2"] = "Note: oil the bushing bore before pressing."
    for r, row in enumerate(BLL37_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bll37-routing.xlsx")
