"""Generate the Excel document of the blind271 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tmk3-routing.xlsx (openpyxl, title rows and a step table, times mixed in seconds and minutes).
The Markdown table (rbk8) and the numbered plain-text instruction (wbm4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TMK3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    (1, "Clamp motor tube", "Clamp the aluminium motor tube in the tube fixture", "tube fixture",
     "1 motor tube p5940 (base)", "20 s", ""),
    (2, "Insert gear motor", "Slide the gear motor unit into the tube until it stops", "insertion press",
     "1 gear motor p5941", "1.5 min", "1"),
    (3, "Fit limit switch module", "Place the limit switch module on the rear shaft end", "ESD tweezers",
     "1 limit switch module p5942", "45 s", "1"),
    (4, "Crimp power leads", "Crimp the four motor leads into the terminals of the connector", "crimping pliers",
     "4 crimp terminals p5943", "1 min", "2; 3"),
    (5, "Press drive adapter", "Press the drive adapter onto the output shaft", "arbor press",
     "1 drive adapter p5944", "30 s", "2"),
    (6, "Screw head end cap", "Put on the head end cap and drive in the two screws", "torque driver",
     "1 head end cap p5946; 2 M4 screws p5945", "40 s", "4; 5"),
    (7, "Set end limits", "Program the upper and lower end limits with the setting tool", "limit setting tool",
     "", "2 min", "6"),
    (8, "Load run test", "Run the motor under load on the test bench and check current and noise",
     "motor test bench", "", "3 min", "7"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: tubular blind motor TMK3"])
    ws.append(["Revision B, motor line 2"])
    ws.append([])
    for row in TMK3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tmk3-routing.xlsx")
