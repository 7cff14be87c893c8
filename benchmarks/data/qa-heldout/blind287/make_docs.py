"""Generate the Excel workbook of the blind287 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hsb2-routing.xlsx (openpyxl, one sheet: a title line, then a step table with op codes 10-80,
times in seconds, a 'Preceding ops' column). The Markdown table (rgw5) and the numbered plain text (drm7)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HSB2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load housing body", "Place the brass housing body in the housing nest, inlet to the left.", "housing nest",
     "1 brass housing body p10148 (base)", 20, ""),
    (20, "Press inlet strainer", "Press the inlet strainer into the inlet port.", "strainer press",
     "1 inlet strainer p10149", 25, "10"),
    (30, "Insert flow straightener", "Drop the flow straightener into the inlet channel behind the strainer.",
     "straightener insertion tool", "1 flow straightener p10150", 30, "20"),
    (40, "Install measuring chamber", "Set the impeller in the measuring chamber and lower both into the housing.",
     "chamber gripper", "1 measuring chamber p10151; 1 impeller p10152", 45, "10"),
    (50, "Seat chamber O-ring", "Roll the O-ring into the groove above the measuring chamber.", "O-ring cone",
     "1 O-ring 28x2 p10147", 35, "40"),
    (60, "Mount clamp ring", "Fit the register clamp ring on the housing and drive in the four screws.",
     "torque driver", "1 register clamp ring p10153; 4 M2 screws p10145", 40, "30; 50"),
    (70, "Leak test", "Pressurise the housing to 16 bar and hold.", "leak tester", "", 60, "60"),
    (80, "Apply type label", "Print the type label with the serial number and stick it on the clamp ring.",
     "label printer", "1 type label p10154", 15, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: brass water meter housing HSB2"])
    ws.append([])
    for row in HSB2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hsb2-routing.xlsx")
