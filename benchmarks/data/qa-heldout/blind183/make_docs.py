"""Generate the Excel document of the blind183 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/iwa2-routing.xlsx (openpyxl: a title line above a step table, op codes 10-80, times in
seconds, Preceding ops naming op codes). The Markdown table (arh6) and the numbered plain-text
instruction (bgv9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IWA2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load anvil forging", "Place the anvil forging in the anvil nest, square drive down.", "anvil nest",
     "1 anvil forging p6488 (base)", 15, ""),
    (20, "Fit hog ring", "Spread the hog ring over the square drive into its groove.", "hog ring pliers",
     "1 hog ring p6489", 25, "10"),
    (30, "Fit O-ring", "Roll the O-ring over the hog ring to retain it.", "O-ring cone",
     "1 9x1.5 O-ring p6490", 20, "20"),
    (40, "Press thrust washer", "Press the thrust washer onto the anvil shoulder.", "arbor press",
     "1 thrust washer p6491", 35, "10"),
    (50, "Insert hammer pins", "Drive the two hammer pins into the anvil lugs.", "pin punch",
     "2 hammer pins p6492", 40, "40"),
    (60, "Mount hammer cage", "Set the hammer cage over the anvil and drive in the four cap screws.", "torque driver",
     "1 hammer cage p6493; 4 M4 cap screws p6487", 55, "30; 50"),
    (70, "Grease hammer mechanism", "Fill the hammer mechanism with impact grease.", "grease gun",
     "1 impact grease p6494", 30, "60"),
    (80, "Impact test", "Run the mechanism on air and measure the impact energy.", "air test bench", "", 90, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "IWA2"
    ws.append(["Routing sheet: impact wrench anvil IWA2"])
    ws.append([])
    for row in IWA2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "iwa2-routing.xlsx")
