"""Generate the Excel workbook of the blind91 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/csg6-routing.xlsx (openpyxl: a title row, a blank row, then a routing table with op codes
10-80, times in seconds as numbers, a Preceding ops column). The Markdown table (rcn3) and the numbered
plain-text instruction (pld5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CSG6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load guard housing", "Place the upper guard housing in the guard fixture.", "guard fixture",
     "1 upper guard housing p8111 (base)", 20, ""),
    (20, "Fit pivot bushing", "Press the pivot bushing into the housing hub.", "arbor press",
     "1 pivot bushing p8112", 30, "10"),
    (30, "Mount lower guard", "Swing the lower guard onto the bushing.", "guard fixture",
     "1 lower guard p8113", 45, "20"),
    (40, "Hook return spring", "Hook the return spring onto the housing post.", "spring hook",
     "1 return spring p8114", 25, "10"),
    (50, "Insert pivot pin", "Push the pivot pin through hub and lower guard and secure it with the retaining ring.",
     "circlip pliers", "1 pivot pin p8115; 1 retaining ring p8104", 35, "30; 40"),
    (60, "Attach retract lever", "Fit the retract lever and drive in both screws.", "torque wrench",
     "1 retract lever p8117; 2 M5 screws p8107", 40, "50"),
    (70, "Stick warning label", "Stick the warning label on the upper guard.", "label applicator",
     "1 warning label p8118", 10, "60"),
    (80, "Swing test", "Cycle the lower guard and check that it snaps back closed.", "guard swing tester",
     "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CSG6"
    ws["A1"] = "Routing: circular saw blade guard CSG6"
    for r, row in enumerate(CSG6_ROWS, start=3):
        for c, val in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=val if val != "" else None)
    wb.properties.creator = "blind91"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "csg6-routing.xlsx")
