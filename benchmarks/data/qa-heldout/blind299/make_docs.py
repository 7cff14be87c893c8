"""Generate the Excel document of the blind299 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ptc3-routing.xlsx (openpyxl, a title row, then a step table with op codes 10-70 and
times in seconds). The Markdown table (scx5) and the numbered plain text (htc9) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PTC3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount clamp body", "Clamp the clamp body in the assembly vice, cylinder bore up.", "assembly vice",
     "1 clamp body p10348 (base)", 20, ""),
    (20, "Stack disc springs", "Stack the disc springs on the drawbar in opposed pairs.", "spring stacking mandrel",
     "24 disc springs p10349; 1 drawbar p10350", 150, "10"),
    (30, "Insert drawbar", "Push the drawbar with its spring stack into the body bore.", "arbor press",
     "", 35, "20"),
    (40, "Fit collet segments", "Place the four collet segments around the gripper head.", "collet fitting ring",
     "4 collet segments p10351", 60, "10"),
    (50, "Insert piston", "Fit the two O-rings on the piston and push it into the cylinder bore.", "seal press",
     "1 piston p10352; 2 O-rings p10353", 45, "30; 40"),
    (60, "Bolt end cap", "Fit the end cap and tighten the four cap screws.", "torque wrench",
     "1 end cap p10354; 4 M6 cap screws p10346", 55, "50"),
    (70, "Clamp force test", "Pull the test stud and read the clamping force on the force gauge.", "clamp force gauge",
     "", 90, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PTC3"
    ws.append(["Routing sheet: power drawbar tool clamp PTC3"])
    ws.append([])
    for row in PTC3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 24, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ptc3-routing.xlsx")
