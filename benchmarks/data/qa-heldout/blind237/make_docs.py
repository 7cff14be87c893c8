"""Generate the Excel workbook of the blind237 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/awl9-routing.xlsx (openpyxl: a title line, then a step table with op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (cpw4) and the numbered
plain-text instruction (blk3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AWL9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Position bedplate", "Set the windlass bedplate on the assembly stand and level it.", "assembly stand",
     "1 windlass bedplate p1828 (base)", 60, ""),
    (20, "Fit gypsy wheel", "Slide the gypsy wheel onto the main shaft and seat it.", "soft mallet",
     "1 gypsy wheel p1829", 75, "10"),
    (30, "Install band brake", "Wrap the brake band around the drum flange and fit both pins.", "pin punch",
     "1 brake band p1830; 2 brake pins p1831", 110, "10"),
    (40, "Mount hydraulic motor", "Offer the hydraulic motor to the gear case and tighten the four bolts.",
     "torque wrench", "1 hydraulic motor p1832; 4 M12 hex bolts p1823", 150, "10"),
    (50, "Couple dog clutch", "Engage the dog clutch between motor output and gypsy wheel.", "alignment gauge",
     "1 dog clutch p1833", 95, "20; 40"),
    (60, "Fit shaft seal", "Press the lip seal into the shaft housing.", "seal press", "1 lip seal p1827", 40, "50"),
    (70, "Adjust brake", "Set the band brake tension with the adjusting nut.", "torque wrench", "", 65, "30; 60"),
    (80, "No-load run", "Run the windlass without load in both directions and check for noise.", "load test rig",
     "", 240, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "AWL9"
    ws.append(["Assembly routing: anchor windlass AWL9"])
    ws.append(["Vertical windlass for 16 mm chain, hydraulic drive."])
    ws.append([])
    for row in AWL9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "awl9-routing.xlsx")
