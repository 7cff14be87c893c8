"""Generate the Excel workbook of the blind267 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lrw6-routing.xlsx (openpyxl: a title row, a note row, a step table with op codes 10-70,
times in seconds, predecessors by op code). The Markdown table (hpj3) and the numbered plain-text
instruction (stw8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LRW6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Place roller", "Place the polyurethane roller in the roller nest", "roller nest",
     "1 polyurethane roller p5770 (base)", 15, ""),
    (20, "Press bearings", "Press the two ball bearings into the roller bore", "bearing press",
     "2 ball bearings 6204 p5771", 40, "10"),
    (30, "Insert spacer tube", "Slide the spacer tube into the roller bore between the bearing seats", "spacer guide",
     "1 spacer tube p5772", 20, "10"),
    (40, "Insert axle", "Press the roller axle through the bearings and the spacer tube", "axle press",
     "1 roller axle p5773", 35, "20; 30"),
    (50, "Fit circlips", "Snap a circlip onto each end of the axle", "circlip pliers",
     "2 circlips p5774", 30, "40"),
    (60, "Grease bearings", "Grease both bearings through the axle bore", "grease gun",
     "1 grease charge p5775", 18, "40"),
    (70, "Spin check", "Spin the roller on the test stand and check for free running", "spin test stand",
     "", 25, "50; 60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "LRW6"
    ws.append(["Routing sheet: fork load roller LRW6"])
    ws.append(["Note: use only bearings from the sealed 2RS batch."])
    ws.append([])
    for row in LRW6_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind267"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lrw6-routing.xlsx")
