"""Generate the Excel document of the blind615 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pmc8-routing.xlsx (openpyxl: a title line, then a step table with Op codes 10-80,
times in seconds and a Preceding ops column). The Markdown table (srb4) and the numbered plain
text instruction (prb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PMC8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp crank arm", "Clamp the forged crank arm in the crank fixture", "crank fixture",
     "1 crank arm p15610 (base)", 30, ""),
    (20, "Press bronze bush", "Press the bronze bush into the crank eye", "bearing press",
     "1 bronze bush p15611", 40, "10"),
    (30, "Ream bush", "Ream the pressed bush to its final bore", "hand reamer", "", 55, "20"),
    (40, "Fit handle grip", "Slide the handle grip over the crank pin", "grip press",
     "1 handle grip p15612", 35, "10"),
    (50, "Drive locking pin", "Drive the locking pin through the grip and the crank pin", "pin punch",
     "1 locking pin p15613", 20, "40"),
    (60, "Mount clutch plate", "Fit the slipping clutch plate to the crank eye and drive in the four screws",
     "torque driver", "1 clutch plate p15614; 4 M4 screws p15605", 50, "30; 50"),
    (70, "Grease clutch", "Apply the grease charge to the clutch teeth", "grease gun",
     "1 grease charge p15615", 15, "60"),
    (80, "Slip torque test", "Check the slip torque of the clutch on the test stand", "torque test stand",
     "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PMC8"
    ws["A1"] = "Work instruction: point machine clutch crank PMC8"
    ws["A2"] = "Hand crank for emergency operation of the point machine."
    for r, row in enumerate(PMC8_ROWS, start=4):
        for c, val in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=val)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pmc8-routing.xlsx")
