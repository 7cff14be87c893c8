"""Generate the Excel document of the blind179 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qcx34-routing.xlsx (openpyxl: a title line, a blank line, then a step table with
operation codes 10-80, times in seconds and a predecessor column naming codes).
The Markdown table (cvk27) and the numbered plain text (fcr52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QCX34_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp coupler body", "Clamp the coupler body in the vice fixture, face up", "vice fixture",
     "1 coupler body p6270 (base)", 15, ""),
    (20, "Insert valve poppet", "Place the valve poppet in the body bore", "assembly tweezers",
     "1 valve poppet p6271", 30, "10"),
    (30, "Fit poppet spring", "Set the poppet spring behind the poppet", "assembly tweezers",
     "1 poppet spring p6272", 20, "20"),
    (40, "Fit O-rings", "Roll the two O-rings into the body grooves", "O-ring cone",
     "2 O-rings p6263", 40, "10"),
    (50, "Mount backup ring", "Work the backup ring in beside the outer O-ring", "pick tool",
     "1 backup ring p6273", 25, "40"),
    (60, "Screw on sleeve", "Screw the threaded sleeve onto the body and tighten it", "torque wrench",
     "1 threaded sleeve p6274", 50, "30; 50"),
    (70, "Fit dust cap", "Press the dust cap over the coupling face", "cap press",
     "1 dust cap p6275", 10, "60"),
    (80, "Leak test", "Connect to the test nipple, pressurise and check for leaks", "hydraulic test bench",
     "", 90, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Screw-to-connect coupler QCX34 — routing sheet"])
    ws.append([])
    for row in QCX34_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind179"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "qcx34-routing.xlsx")
