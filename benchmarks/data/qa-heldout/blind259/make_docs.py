"""Generate the Excel document of the blind259 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sdr8-routing.xlsx (openpyxl, one sheet, a title row and a step table, times in seconds).
The Markdown table (pph3) and the numbered plain-text instruction (fsv5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SDR8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load drive frame", "Place the drive frame in the drive nest.", "drive nest",
     "1 drive frame p4887 (base)", 15, ""),
    (2, "Fit lead screw", "Insert the lead screw into the frame bearings.", "screw fixture",
     "1 lead screw p4888", 35, "1"),
    (3, "Install half-nut", "Place the half-nut on the lead screw and fix it with two screws.", "torque driver",
     "1 half-nut p4889; 2 M2 screws p4885", 40, "2"),
    (4, "Mount plunger clamp arm", "Snap the plunger clamp arm onto the frame pivot.", "snap fixture",
     "1 plunger clamp arm p4890", 25, "1"),
    (5, "Attach force sensor", "Screw the plunger force sensor to the half-nut carriage.", "torque driver",
     "1 force sensor p4891", 30, "3; 4"),
    (6, "Calibrate force sensor", "Apply the reference loads and record the sensor offsets.", "force gauge",
     "", 60, "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SDR8"
    ws.append(["Syringe driver mechanism SDR8 - assembly routing"])
    for row in SDR8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sdr8-routing.xlsx")
