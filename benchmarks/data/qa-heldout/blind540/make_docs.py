"""Generate the Excel document of the blind540 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mfs3-routing.xlsx (openpyxl: a title line, a note line, then an Op-coded step table with
times in seconds and a Preceding ops column). The Markdown table (ntr6) and the numbered plain-text
instruction (ctv9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MFS3_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
MFS3_ROWS = [
    (10, "Load follower body", "Place the follower body in the follower nest, rail groove down.", "follower nest",
     "1 follower body p14348 (base)", 15, ""),
    (20, "Press pawl pivot pin", "Press the pawl pivot pin into the follower body cross bore.", "arbor press",
     "1 pawl pivot pin p14349", 30, "10"),
    (30, "Fit feed pawl", "Hang the feed pawl on the pivot pin so it swings freely.", "pawl tweezers",
     "1 feed pawl p14350", 25, "20"),
    (40, "Insert constant-force spring", "Wind the constant-force spring onto its drum and seat it in the body pocket.",
     "spring hook", "1 constant-force spring p14351", 50, "10"),
    (50, "Attach pusher shoe", "Put the pusher shoe on the follower and drive in the two screws.", "torque driver",
     "1 pusher shoe p14352; 2 M3 screws p14353", 35, "30; 40"),
    (60, "Grease slide rail", "Apply a thin film of slide grease along both rail grooves.", "grease dispenser",
     "1 slide grease p14354", 20, "50"),
    (70, "Slide test", "Run the follower along the gauge rail and check it returns without sticking.", "follower gauge",
     "", 40, "60"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "MFS3 routing"
    ws.append(["Routing sheet: magazine follower MFS3"])
    ws.append(["Strip magazine, 21 degree. Check the spring drum for burrs before use."])
    ws.append([])
    ws.append(list(MFS3_HEADER))
    for row in MFS3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 28, 70, 20, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "mfs3-routing.xlsx")
