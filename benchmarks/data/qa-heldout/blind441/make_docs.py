"""Generate the Excel workbook of the blind441 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rfl5-routing.xlsx (openpyxl: a title line, a note line, then a step table with op codes
10-80, times in seconds as numbers, preceding ops naming op codes). The Markdown table (drb3) and the
numbered plain-text instruction (hmf6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RFL5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount base frame", "Put the ruffler base frame on the assembly jig.", "ruffler jig",
     "1 ruffler base frame p12706 (base)", 25, ""),
    (20, "Insert ruffling blade", "Slide the ruffling blade into the frame guide.", "blade pliers",
     "1 ruffling blade p12707", 40, "10"),
    (30, "Fit separator plate", "Lay the separator plate under the blade.", "ruffler jig",
     "1 separator plate p12708", 35, "20"),
    (40, "Hook fork arm", "Hook the fork arm onto the frame pivot.", "blade pliers",
     "1 fork arm p12709", 30, "10"),
    (50, "Set adjusting screw", "Turn the stitch adjusting screw with its return spring into the frame.",
     "jeweller's screwdriver", "1 adjusting screw p12710; 1 return spring p12711", 50, "40"),
    (60, "Fasten side plates", "Fasten both side plates to the frame with the four cheese-head screws.",
     "jeweller's screwdriver", "2 side plates p12712; 4 M2 cheese-head screws p12713", 70, "30; 50"),
    (70, "Check ruffle depth", "Measure the blade stroke at setting 6.", "feeler gauge", "", 45, "60"),
    (80, "Test on fabric strip", "Ruffle a cotton test strip and check the pleat spacing.",
     "test sewing machine", "", 120, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "RFL5"
    ws["A1"] = "Routing sheet: ruffler presser foot RFL5"
    ws["A2"] = "Note: oil the fork pivot lightly before test sewing."
    for r, row in enumerate(RFL5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 60, 24, 50, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind441"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rfl5-routing.xlsx")
