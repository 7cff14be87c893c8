"""Generate the Excel document of the blind289 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rsw5-routing.xlsx (openpyxl, title rows and one step table, times in seconds, no
predecessor column: the steps run in document order). The Markdown table (pgl3) and the numbered
plain-text instruction (agr9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RSW5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (1, "Mount housing", "Put the swivel housing in the assembly fixture", "assembly fixture",
     "1 swivel housing p10170 (base)", 20),
    (2, "Press bearings", "Press the two ball bearings into the housing bore", "arbor press",
     "2 ball bearings p10171", 45),
    (3, "Insert vane shaft", "Fit the vane seal on the vane shaft and insert the shaft through the bearings",
     "seal installation cone", "1 vane shaft p10172; 1 vane seal p10173", 50),
    (4, "Fit stop bolts", "Screw in the two stop bolts, each with its shock absorber", "torque driver",
     "2 stop bolts p10174; 2 shock absorbers p10175", 65),
    (5, "Mount cover", "Put the cover on and drive in the four screws", "torque driver",
     "1 cover p10176; 4 M3 screws p10165", 40),
    (6, "Set swivel angle", "Adjust the stop bolts to a swivel angle of 180 degrees", "angle gauge", "", 35),
    (7, "Leak test", "Pressurise both ports at 6 bar and check the pressure drop", "leak tester", "", 90),
    (8, "Cycle test", "Run 500 swivel cycles and check end-position damping", "pneumatic test stand", "", 120),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Rotary swivel unit RSW5 - assembly routing"
    ws["A2"] = "Vane-type swivel drive, 180 degrees, with adjustable end stops."
    for r, row in enumerate(RSW5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rsw5-routing.xlsx")
