"""Generate the Excel workbook of the blind312 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dvs8-routing.xlsx (openpyxl, a title line above a routing table with op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (rpf2) and the numbered plain-text
instruction (dsf5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DVS8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load clamp body", "Place the clamp body in the vise nest, dovetail groove up.", "clamp vise",
     "1 clamp body p10550 (base)", 20, ""),
    (20, "Insert clamp jaw", "Slide the moving jaw into the body slot.", "jaw guide",
     "1 clamp jaw p10551", 30, "10"),
    (30, "Fit jaw springs", "Set the two compression springs behind the jaw.", "spring hook",
     "2 jaw springs p10552", 45, "20"),
    (40, "Press locating pins", "Press the two dowel pins into the base holes.", "bearing press",
     "2 dowel pins p10553", 35, "10"),
    (50, "Thread clamp knob", "Screw the clamp knob through the body into the jaw and secure it with the two set screws.",
     "torque driver", "1 clamp knob p10554; 2 M3 set screws p10546", 60, "30; 40"),
    (60, "Fit safety screw", "Drive in the safety stop screw at the groove end.", "hex key set",
     "1 safety screw p10555", 25, "50"),
    (70, "Apply scale label", "Stick the scale label along the clamp side.", "label applicator",
     "1 scale label p10556", 15, "60"),
    (80, "Clamp function test", "Clamp a dovetail test bar and check the holding force.", "pull tester",
     "", 90, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Dovetail saddle clamp DVS8 — assembly routing"
    ws["A2"] = "Revision A. Vixen-size saddle, single knob."
    for r, row in enumerate(DVS8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind312"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dvs8-routing.xlsx")
