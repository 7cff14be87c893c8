"""Generate the Excel workbook of the blind315 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ddf7-routing.xlsx (openpyxl: a title row, then a step table with Step/After columns,
times in seconds as numbers). The Markdown table (grh3) and the numbered plain text (bbt6) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DDF7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Press bearings onto axle", "Press the two ball bearings onto the front axle up to the shoulder.",
     "hydraulic press", "1 front axle p10608 (base); 2 ball bearings p10609", 40, ""),
    (2, "Mount stator", "Slide the wound stator onto the axle and lock it with the key.",
     "stator fixture", "1 wound stator p10610", 60, "1"),
    (3, "Fit hall sensors", "Set the three hall sensors into the stator slots.",
     "sensor tweezers", "3 hall sensors p10602", 80, "2"),
    (4, "Bond rotor magnets", "Bond the rotor magnets into the hub shell and let the adhesive set.",
     "magnet jig", "46 rotor magnets p10611; 1 hub shell p10612", 300, "1"),
    (5, "Close side covers", "Join shell and stator and fasten both side covers with the M4 screws.",
     "torque driver", "2 side covers p10613; 8 M4 shell screws p10607", 120, "3; 4"),
    (6, "Solder motor connector", "Solder the motor cable ends to the waterproof connector.",
     "soldering iron", "1 motor connector p10614", 90, "5"),
    (7, "Run test", "Run the motor on the test bench and record the back-EMF.",
     "motor test bench", "", 150, "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Direct-drive front hub motor DDF7 — assembly routing"
    ws["A2"] = "Rev. A, line M3"
    for r, row in enumerate(DDF7_ROWS, start=4):
        for c, val in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=val)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ddf7-routing.xlsx")
