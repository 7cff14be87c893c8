"""Generate the Excel document of the blind495 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rlm3-routing.xlsx (openpyxl: a title row, a note row, then a step table with an After
column and no time column). The Markdown table (tsh4), the CSV routing sheet (npa9) and the
numbered plain-text instruction (fsh8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RLM3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    (1, "Clamp lens", "Clamp the tinted lens in the lens holder, drill holes up.", "lens holder",
     "1 tinted lens p13612 (base)", None),
    (2, "Press lens bushings", "Press the plastic bushings into the two drill holes of the lens.", "bushing press",
     "2 lens bushings p13613", "1"),
    (3, "Mount endpiece", "Set the endpiece on the outer hole and drive the hinge screw through the bushing.",
     "precision screwdriver", "1 endpiece p13614; 1 hinge screw M1.4 p13605", "2"),
    (4, "Mount bridge half", "Set the bridge half on the inner hole and drive the lens screw through the bushing.",
     "precision screwdriver", "1 bridge half p13615; 1 lens screw p13616", "2"),
    (5, "Tighten lock nuts", "Run a lock nut onto each screw end behind the lens and tighten it.", "nut driver",
     "2 lock nuts p13617", "3; 4"),
    (6, "Attach temple", "Hook the temple arm into the endpiece hinge and close it with the hinge screw.",
     "precision screwdriver", "1 temple arm p13602; 1 hinge screw M1.4 p13605", "5"),
    (7, "Check lens fit", "Check that the lens does not turn and shows no cracks at the holes.", "magnifier lamp",
     None, "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "RLM3"
    ws["A1"] = "Assembly routing: rimless lens mount RLM3"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: handle the lens only with gloves."
    for r, row in enumerate(RLM3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEF", (6, 22, 70, 22, 46, 8)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind495"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rlm3-routing.xlsx")
