"""Generate the Excel workbook of the blind172 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hpu8-routing.xlsx (openpyxl, a title row above a step table with op codes 10-80,
times in seconds as numbers, preceding ops naming codes). The Markdown table (mrb4) and the
numbered plain-text instruction (stt6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HPU8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount pump motor", "Set the DC pump motor on the assembly stand, shaft up.", "assembly stand",
     "1 DC pump motor p8688 (base)", 25, ""),
    (20, "Fit gear pump", "Couple the gear pump to the motor shaft and bolt it down.", "torque wrench",
     "1 gear pump p8689; 4 M8 screws p8690", 70, "10"),
    (30, "Mount manifold block", "Bolt the manifold block to the motor end cap with the two O-rings.", "hex key",
     "1 manifold block p8692; 2 O-rings p8693", 60, "10"),
    (40, "Install relief valve", "Screw the pressure relief valve into the manifold block.", "torque wrench",
     "1 relief valve p8691", 35, "30"),
    (50, "Attach oil tank", "Slide the oil tank over the gear pump and clamp it to the manifold.", "hex key",
     "1 oil tank p8694; 1 hose clamp p8695", 80, "20; 40"),
    (60, "Fill hydraulic oil", "Fill hydraulic oil up to the max mark on the tank.", "oil dispenser", "", 90, "50"),
    (70, "Connect motor leads", "Crimp the cable lugs on the motor leads and connect them to the solenoid.",
     "crimping tool", "2 cable lugs p8696", 45, "50"),
    (80, "Pressure test", "Run the unit against the test rig and check the relief valve opens at 175 bar.",
     "pressure test rig", "", 120, "60; 70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "HPU8"
    ws.append(["Routing sheet: hydraulic pump unit HPU8"])
    ws.append([])
    for row in HPU8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hpu8-routing.xlsx")
