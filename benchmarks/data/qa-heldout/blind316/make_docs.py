"""Generate the Excel document of the blind316 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psh8-routing.xlsx (openpyxl: a title line, a product family line and a step table with
op codes 10-70, times in seconds, predecessors in a "Preceding ops" column).
The Markdown table (ldc4) and the numbered plain-text instruction (dvc7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSH8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load spray body", "Place the spray head body in the body nest, hose end down.", "body nest",
     "1 spray head body p10628 (base)", 15, ""),
    (20, "Insert diverter valve", "Press the diverter valve into the body until it sits flush.", "seal press",
     "1 diverter valve p10629", 35, "10"),
    (30, "Fit spray face", "Lay the face gasket in the front recess and clip the spray face over it.", "spray face jig",
     "1 spray face p10630; 1 face gasket p10631", 40, "20"),
    (40, "Press hose connector", "Slide the O-ring onto the hose connector and press the connector into the body tail.",
     "seal press", "1 hose connector p10632; 1 stem O-ring p10625", 30, "10"),
    (50, "Mount toggle button", "Hook the button spring onto the toggle button and snap the button into its window.",
     "spring hook", "1 toggle button p10633; 1 button spring p10634", 25, "20"),
    (60, "Close housing shells", "Put the back shell on and drive in the two screws.", "torque wrench",
     "2 M3 screws p10627", 50, "30; 40; 50"),
    (70, "Spray pattern test", "Run water at 3 bar and check the spray and stream patterns and the toggle.",
     "flow test bench", "", 90, "60"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "PSH8"
    ws["A1"] = "Routing sheet: pull-out spray head PSH8"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Product family: pull-out spray heads"
    start = 4
    for i, row in enumerate(PSH8_ROWS):
        for j, value in enumerate(row, start=1):
            cell = ws.cell(row=start + i, column=j, value=value)
            if i == 0:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind316"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "psh8-routing.xlsx")
