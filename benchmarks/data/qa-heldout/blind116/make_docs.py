"""Generate the Excel document of the blind116 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tlp5-work-instruction.xlsx (openpyxl, a title row and a step table, times in minutes).
The Markdown table (bfb8), the CSV routing sheet (rcm3) and the numbered text (wlm2) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TLP5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Clamp mounting plate", "Clamp the mounting plate in the plate fixture", "plate fixture",
     "1 mounting plate p1931 (base)", 0.5, None),
    (2, "Press threaded boss", "Press the threaded boss into the centre of the plate", "arbor press",
     "1 threaded boss p1932", 1, "1"),
    (3, "Weld gusset", "Spot-weld the corner gusset to the plate edge", "spot welder",
     "1 corner gusset p1933", 2, "1"),
    (4, "Fit leveller foot", "Screw the leveller foot into the threaded boss", "leveller wrench",
     "1 leveller foot p1934", 0.5, "2"),
    (5, "Bolt plate to gusset", "Drive the four hex bolts through plate and gusset", "torque driver",
     "4 M6 hex bolts p1905", 1.5, "3; 4"),
    (6, "Apply rubber pad", "Stick the anti-slip rubber pad under the plate", "pad applicator",
     "1 rubber pad p1935", 0.5, "5"),
    (7, "Final inspection", "Check plate flatness and bolt torque", "flatness gauge", None, 1, "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TLP5"
    ws.append(["Work instruction: table leg plate TLP5"])
    ws.append([])
    for row in TLP5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tlp5-work-instruction.xlsx")
