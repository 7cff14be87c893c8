"""Generate the Excel workbook of the blind417 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tmc2-routing.xlsx (openpyxl: a title row, a blank row, then a step table with
Op codes 10-70, times in minutes as numbers, predecessors naming op codes).
The Markdown table (ctc4), the CSV routing sheet (aer9) and the numbered text (asc6) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TMC2_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Time (min)", "Predecessors"),
    (10, "Load cartridge body", "Place the cartridge body in the holding fixture.", "holding fixture",
     "1 cartridge body p12308 (base)", 0.25, None),
    (20, "Insert wax element", "Drop the wax thermo element into the body bore, stem up.", "element gripper",
     "1 wax thermo element p12309", 0.5, "10"),
    (30, "Fit return spring", "Set the return spring over the element stem.", "spring hook",
     "1 return spring p12310", 0.5, "20"),
    (40, "Fit body O-rings", "Roll the three O-rings into the outer grooves of the body.", "O-ring cone",
     "3 O-rings p12306", 1, "10"),
    (50, "Mount regulating piston", "Push the regulating piston onto the element until it seats.", "element gripper",
     "1 regulating piston p12311", 0.75, "30"),
    (60, "Screw in adjusting spindle", "Screw the temperature adjusting spindle into the body head and tighten it.",
     "torque wrench", "1 adjusting spindle p12312", 1.5, "40; 50"),
    (70, "Calibrate temperature", "Set the mixed water to 38 °C on the test rig and lock the spindle position.",
     "thermostat test rig", None, 3, "60"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TMC2"
    ws.append(["Thermostatic mixer cartridge TMC2"])
    ws.append([])
    for row in TMC2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 28, 70, 20, 32, 11, 13)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind417"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tmc2-routing.xlsx")
