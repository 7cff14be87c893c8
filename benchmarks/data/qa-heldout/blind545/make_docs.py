"""Generate the Excel document of the blind545 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/pss47-routing.xlsx (openpyxl: a title row, a note row and a step table with step
numbers 1-7, times in minutes, predecessor steps).
The Markdown table (yba36), the CSV routing sheet (pls84) and the numbered plain-text
instruction (ybs52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSS47_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors")
PSS47_ROWS = [
    (1, "Lay out seal segments", "Lay the two seal segments in the bonding jig with the joint faces aligned.",
     "bonding jig", "2 seal segments p14438 (base)", 1, ""),
    (2, "Bond segment joints", "Apply joint adhesive to both joint faces and close the jig.",
     "adhesive dispenser", "1 joint adhesive p14439", 2.5, "1"),
    (3, "Insert garter spring", "Lay the garter spring into the spring groove of the bonded ring.",
     "spring hook", "1 garter spring p14434", 0.75, "2"),
    (4, "Grease sealing lips", "Apply seal grease to both sealing lips.", "grease gun",
     "1 seal grease p14435", 0.5, "2"),
    (5, "Press seal into clamping ring", "Press the bonded seal into the groove of the clamping ring.",
     "seal press", "1 clamping ring p14436", 1.5, "3, 4"),
    (6, "Tighten clamping screws", "Set the sixteen M8 screws in the clamping ring and tighten them crosswise.",
     "torque wrench", "16 M8 screws p14437", 3, "5"),
    (7, "Joint gap inspection", "Check both bonded joints for gaps with the feeler gauge.", "feeler gauge",
     "", 1, "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PSS47"
    ws.append(["Routing sheet: split pitch bearing seal PSS47"])
    ws.append(["Note: the joint adhesive is an irritant; wear nitrile gloves at steps with the dispenser."])
    ws.append([])
    ws.append(list(PSS47_HEADER))
    for row in PSS47_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 28, 70, 20, 30, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pss47-routing.xlsx")
