"""Generate the Excel document of the blind141 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dsm41-routing.xlsx (openpyxl, title row, op codes 10-80, times in seconds, predecessors).
The Markdown table (dal41) and the numbered plain-text instruction (tsb41) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DSM41_HEADER = ["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"]
DSM41_ROWS = [
    (10, "Load mounting plate", "Put the galvanised mounting plate in the assembly fixture",
     "assembly fixture", "1 mounting plate p4920 (base)", 15, None),
    (20, "Fit duct gasket", "Roll the foam duct gasket onto the plate underside",
     "gasket roller", "1 duct gasket p4921", 30, "10"),
    (30, "Press probe sleeve", "Press the probe sleeve into the centre hole of the plate",
     "arbor press", "1 probe sleeve p4922", 35, "10"),
    (40, "Tighten sleeve nut", "Run the sleeve nut down and tighten it to 4 Nm",
     "torque wrench", "1 sleeve nut p4923", 25, "30"),
    (50, "Insert sensor probe", "Slide the temperature probe with its O-ring into the sleeve to the depth mark",
     "depth gauge", "1 temperature probe p4924; 1 O-ring p4925", 40, "20; 40"),
    (60, "Screw terminal cover", "Fit the terminal cover and drive in the four self-tapping screws",
     "electric screwdriver", "1 terminal cover p4926; 4 self-tapping screws p4927", 50, "50"),
    (70, "Apply ID label", "Print the ID label and stick it on the terminal cover",
     "label printer", "1 ID label p4918", 10, "60"),
    (80, "Leak test", "Clamp the mount on the test duct and check for air leakage at 500 Pa",
     "duct leak tester", None, 60, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Duct sensor mount DSM41 (rev. C)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(DSM41_HEADER)
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in DSM41_ROWS:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 24
    ws.column_dimensions["C"].width = 70
    ws.column_dimensions["E"].width = 48
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dsm41-routing.xlsx")
