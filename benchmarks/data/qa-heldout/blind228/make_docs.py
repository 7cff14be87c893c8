"""Generate the Excel workbook of the blind228 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scg5-routing.xlsx (openpyxl, title row and a step table with op codes 10-80, times in seconds).
The Markdown table (ssv2) and the numbered plain-text instruction (ksc3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCG5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load chassis pan", "Place the chassis pan in the chassis jig", "chassis jig",
     "1 chassis pan p8387 (base)", 15, ""),
    (20, "Press motor", "Press the can motor into the motor pod", "arbor press", "1 can motor p8388", 35, "10"),
    (30, "Fit pinion gear", "Push the pinion gear onto the motor shaft", "pinion press", "1 pinion gear p8389", 25, "20"),
    (40, "Install rear axle", "Slide the rear axle through the two axle bushings", "axle jig",
     "1 rear axle p8392; 2 axle bushings p8393", 40, "10"),
    (50, "Mount crown gear", "Fit the crown gear on the axle and tighten its grub screw", "hex key",
     "1 crown gear p8394", 30, "40"),
    (60, "Fasten motor clip", "Fix the motor clip over the motor with two M2 screws", "nut driver",
     "1 motor clip p8395; 2 M2 screws p8390", 45, "30; 50"),
    (70, "Fit guide blade", "Clip the guide blade into the nose and trim the pickup braids", "hobby knife",
     "1 guide blade p8396; 2 pickup braids p8397", 50, "60"),
    (80, "Run test", "Run the chassis on the rolling road and check the gear mesh", "rolling road", "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: slot car chassis SCG5"])
    ws.append([])
    for row in SCG5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scg5-routing.xlsx")
