"""Generate the Excel workbook of the blind209 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/agr8-routing.xlsx (openpyxl): a sheet "AGR8" with a title row, a note row and a
step table (times in minutes as numbers, a Predecessors column), and a second sheet "Revisions"
without a step table. The Markdown table (rtu6), the CSV routing sheet (lvc3) and the numbered
plain-text instruction (vgn2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AGR8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"),
    (1, "Load gripper body", "Put the gripper body in the gripper fixture, piston bore up.", "gripper fixture",
     "1 gripper body p9493 (base)", 0.5, None),
    (2, "Insert piston", "Push the sealed piston over the cone into the cylinder bore.", "seal installation cone",
     "1 piston p9495", 1, "1"),
    (3, "Mount gripper jaws", "Set both jaws on their pivot axes in the body slots.", "jaw alignment gauge",
     "2 gripper jaws p9494", 1.5, "1"),
    (4, "Link jaws to piston", "Couple the jaw levers to the piston rod head with the link pins.", "pin punch",
     None, 0.75, "2; 3"),
    (5, "Screw on cover plate", "Put the cover plate on and drive in the two screws.", "torque screwdriver",
     "1 cover plate p9496; 2 M4 socket head screws p9480", 1, "4"),
    (6, "Grip force test", "Close the jaws at 6 bar on the load cell and record the grip force.", "force gauge",
     None, 2, "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "AGR8"
    ws["A1"] = "Work instruction: angle gripper AGR8"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Note: pneumatic 90-degree angle gripper; grease the pivot axes before mounting the jaws."
    for r, row in enumerate(AGR8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 24, 48, 11, 14)):
        ws.column_dimensions[col].width = width
    rev = wb.create_sheet("Revisions")
    rev.append(("Rev.", "Date", "Change"))
    rev.append(("A", "2026-11-02", "First issue"))
    rev.append(("B", "2026-12-01", "Grip force test at 6 bar"))
    wb.properties.creator = "blind209"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "agr8-routing.xlsx")
