"""Generate the Excel document of the blind716 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scb8-routing.xlsx (openpyxl: two title lines, then a step table with op codes 10-80,
times in seconds, a "Preceding op" column). The Markdown table (dtl4) and the numbered plain-text
instruction (dul6, no times, no predecessors: document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCB8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding op"),
    (10, "Load clamp collar", "Place the seat clamp collar in the collar nest, slot facing up.", "collar nest",
     "1 seat clamp collar p17288 (base)", 15, ""),
    (20, "Insert barrel nut", "Push the barrel nut into the nut bore of the collar.", "barrel nut driver",
     "1 barrel nut p17290", 25, "10"),
    (30, "Fit washers", "Slide the two conical washers onto the clamp bolt.", "washer jig",
     "1 clamp bolt p17289; 2 conical washers p17291", 30, "10"),
    (40, "Grease bolt thread", "Brush assembly grease onto the thread of the clamp bolt.", "grease brush",
     "1 assembly grease p17292", 20, "30"),
    (50, "Thread in bolt", "Run the bolt through the collar ears into the barrel nut by hand.", "hex key 4 mm",
     "", 35, "20; 40"),
    (60, "Torque bolt", "Tighten the clamp bolt to 5 Nm.", "torque wrench", "", 25, "50"),
    (70, "Apply torque label", "Stick the 5 Nm torque label next to the bolt head.", "label applicator",
     "1 torque label p17294", 15, "60"),
    (80, "Final inspection", "Check the washer seating and the label position.", "magnifier lamp", "", 40, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SCB8"
    ws.append(["Routing sheet: seat clamp bolt SCB8"])
    ws.append(["34.9 mm alloy seat clamp, single bolt with barrel nut"])
    ws.append([])
    for row in SCB8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scb8-routing.xlsx")
