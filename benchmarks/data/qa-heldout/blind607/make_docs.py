"""Generate the Excel document of the blind607 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mgl3-work-plan.xlsx (openpyxl): a letterhead line, a note line, the step table with times
in minutes and no predecessor column (the steps follow document order), and a Total row.
The Markdown table (gtl5), the CSV routing sheet (wcm7) and the prose text (tcm2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MGL3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    (1, "Clamp latch body", "Clamp the magnetic latch body in the latch fixture", "latch fixture",
     "1 latch body p15467 (base)", 0.5),
    (2, "Glue magnet", "Glue the neodymium magnet into the pocket of the body", "glue dispenser",
     "1 neodymium magnet p15468", 1),
    (3, "Rivet lock lever", "Rivet the child lock lever onto the body with the pivot pin", "rivet press",
     "1 lock lever p15469; 1 pivot pin p15464", 0.75),
    (4, "Fit return spring", "Hook the return spring between the lock lever and the body", "spring hook",
     "1 return spring p15477", 0.5),
    (5, "Snap end cap", "Snap the end cap onto the open end of the body", "cap press",
     "1 end cap p15478", 0.25),
    (6, "Pull test", "Measure the holding force of the magnet with the pull gauge", "pull gauge", "", 1.5),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Work plan"
    ws["A1"] = "Magnetic gate latch MGL3 — work plan"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Note: keep the magnets away from the screen of the line PC."
    start = 4
    for i, row in enumerate(MGL3_ROWS):
        for j, val in enumerate(row):
            c = ws.cell(row=start + i, column=1 + j, value=val)
            if i == 0:
                c.font = Font(bold=True)
    total_row = start + len(MGL3_ROWS)
    ws.cell(row=total_row, column=1, value="Total")
    ws.cell(row=total_row, column=6, value=4.5)
    for col, width in zip("ABCDEF", (6, 20, 55, 18, 40, 11)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind607"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "mgl3-work-plan.xlsx")
