"""Generate the Excel workbook of the blind659 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mla9-routing.xlsx (openpyxl: a title line, then a step table with op codes 10-80,
times in seconds, preceding ops). The Markdown table (drb6) and the numbered plain-text
instruction (cml3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MLA9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load latch housing", "Place the latch housing in the latch fixture.", "latch fixture",
     "1 latch housing p16346 (base)", 12, ""),
    (20, "Insert latch pawl", "Drop the latch pawl into the housing pocket.", "pawl tweezers",
     "1 latch pawl p16347", 18, "10"),
    (30, "Fit latch springs", "Set the two compression springs behind the pawl.", "spring hook",
     "2 latch springs p16348", 22, "20"),
    (40, "Press pivot pin", "Press the pivot pin through the housing and the pawl.", "arbor press",
     "1 pivot pin p16349", 30, "30"),
    (50, "Mount release lever", "Place the release lever on the housing boss.", "latch fixture",
     "1 release lever p16350", 25, "10"),
    (60, "Fasten cover plate", "Put the cover plate on and drive in the two screws.", "torque driver",
     "1 cover plate p16351; 2 M3 screws p16352", 40, "40; 50"),
    (70, "Lubricate pawl tip", "Brush lithium grease onto the pawl tip through the cover slot.", "grease brush",
     "1 lithium grease p16342", 10, "60"),
    (80, "Latch function test", "Cycle the latch twenty times and check that the pawl catches every time.",
     "latch tester", "", 45, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: magazine latch MLA9"])
    ws.append([])
    for row in MLA9_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind659"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "mla9-routing.xlsx")
