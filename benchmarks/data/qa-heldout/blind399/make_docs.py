"""Generate the Excel document of the blind399 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsw73-routing.xlsx (openpyxl, title lines above a step table, op codes 10-70, times in seconds,
a Preceding ops column). The Markdown table (ekb29) and the numbered plain text (kpb61) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSW73_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load switch housing", "Place the switch housing in the switch fixture", "switch fixture",
     "1 switch housing p12008 (base)", 15, ""),
    (20, "Insert bimetal disc", "Drop the snap-action bimetal disc into the steam cup", "disc tweezers",
     "1 bimetal disc p12009", 25, "10"),
    (30, "Fit contact spring", "Set the contact spring arm with its silver rivet on the terminal post",
     "spring hook", "1 contact spring p12010; 1 silver contact rivet p12011", 35, "10"),
    (40, "Rivet terminal tabs", "Rivet the two terminal tabs to the housing", "arbor press",
     "2 terminal tabs p12012", 40, "30"),
    (50, "Set push rod", "Insert the ceramic push rod between the disc and the spring arm", "disc tweezers",
     "1 ceramic push rod p12013", 20, "20; 40"),
    (60, "Screw switch cover", "Fit the switch cover and drive in the two screws", "torque driver",
     "1 switch cover p12014; 2 ST3.5 screws p12006", 30, "50"),
    (70, "Calibrate trip point", "Heat the steam cup in the oven and turn the adjuster until the disc snaps",
     "calibration oven", "", 60, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Kettle steam thermostat switch TSW73"
    ws["A2"] = "Routing sheet, rev. C"
    for r, row in enumerate(TSW73_ROWS, start=4):
        for c, val in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=val)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tsw73-routing.xlsx")
