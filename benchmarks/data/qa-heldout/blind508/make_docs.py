"""Generate the Excel workbook of the blind508 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ksv3-routing.xlsx (openpyxl: a title row above a step table with op codes 10-80,
times in seconds as numbers, predecessors as op codes). The Markdown table (qph7) and the
numbered plain-text instruction (zbp5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KSV3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Fix valve body", "Place the brass valve body in the valve vise.", "valve vise",
     "1 valve body p13830 (base)", 15, ""),
    (20, "Insert valve ball", "Drop the chrome ball into the body seat.", "assembly tweezers",
     "1 valve ball p13831", 20, "10"),
    (30, "Press seat rings", "Press both PTFE seat rings into the body, one each side of the ball.", "arbor press",
     "2 PTFE seat rings p13832", 40, "20"),
    (40, "Insert valve stem", "Push the valve stem with its two O-rings into the stem bore.", "stem guide",
     "1 valve stem p13833; 2 stem O-rings p13834", 30, "10"),
    (50, "Tighten gland nut", "Put thread locker on the gland nut and screw it down over the stem.", "torque wrench",
     "1 gland nut p13835; 1 thread locker p13824", 35, "30; 40"),
    (60, "Mount lever", "Fit the operating lever on the stem and fasten it with the lever screw.", "hex key",
     "1 operating lever p13836; 1 lever screw p13837", 25, "50"),
    (70, "Attach steam wand", "Screw the steam wand tube into the outlet port.", "torque wrench",
     "1 steam wand tube p13838", 45, "50"),
    (80, "Leak test", "Pressurise the valve to 2 bar and check the stem and wand joint for leaks.", "leak test rig",
     "", 90, "60; 70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: steam wand ball valve KSV3"
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in KSV3_ROWS:
        ws.append(list(row))
    for cell in ws[3]:
        cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 20, 60, 18, 42, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ksv3-routing.xlsx")
