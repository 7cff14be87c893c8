"""Generate the Excel workbook of the blind201 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bsv3-routing.xlsx (openpyxl: a title row, a note row, then a step table with
times in minutes as numbers). The Markdown table (nzb4), the CSV routing sheet (bcl7) and the
numbered plain-text instruction (ils5, no times, no predecessors) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BSV3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Mount valve body", "Clamp the valve body in the valve fixture, ball bore up.", "valve fixture",
     "1 valve body p9160 (base)", 0.5, ""),
    (2, "Insert control ball", "Drop the control ball into the body and turn it to the closed position.",
     "valve fixture", "1 control ball p9161", 0.5, "1"),
    (3, "Press ball seats", "Press the two PTFE seats against the ball from both ends.", "press-in tool",
     "2 PTFE ball seats p9162", 1, "2"),
    (4, "Fit stem seals", "Roll both O-rings onto the valve stem.", "O-ring cone",
     "2 O-rings p9143; 1 valve stem p9163", 1, "1"),
    (5, "Insert valve stem", "Push the sealed stem into the body until its tang engages the ball slot.",
     "press-in tool", "", 1.5, "3; 4"),
    (6, "Mount actuator", "Set the electric actuator on the stem and fasten it with four screws and washers.",
     "torque wrench", "1 electric actuator p9164; 4 actuator screws p9165; 4 flat washers p9156", 2, "5"),
    (7, "Fit bypass fitting", "Screw the bypass fitting into the return port.", "open-end spanner",
     "1 bypass fitting p9166", 0.5, "6"),
    (8, "Switching test", "Switch the valve open and closed at 15 bar and check the flow on the gauge.",
     "valve test bench", "", 3, "7"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Boom section valve BSV3 — assembly routing"
    ws["A2"] = "Note: grease the stem O-rings with silicone grease only."
    for r, row in enumerate(BSV3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 60, 11, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bsv3-routing.xlsx")
