"""Write the office documents of the blind591 held-out set into docs/ (needs openpyxl and fpdf2).

    /work/wt/lead/.venv/bin/python make_docs.py

docs/gpn5-routing.xlsx: an Excel routing workbook for the gate pin GPN5 (a title row and a note row
above the header, op codes 10-80, times in seconds as numbers, predecessors by op code; branches
after op 10 into 20 / 30 / 40, joins at 60 and 70).
docs/thp7-work-instruction.pdf: a text PDF for the T-handle pin THP7, a ruled step table with times
in minutes (0.5-1.5 min) and an After column (branch after step 1 into 2 / 4, join at 5).
The Markdown table (oarlock socket OLS3) and the numbered plain text (oarlock gate ORG2, no times,
no predecessors: document order) in docs/ are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

GPN5_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
GPN5_ROWS = [
    (10, "Load pin blank", "Load the stainless pin blank into the collet fixture, head up",
     "collet fixture", "1 pin blank p15207 (base)", 20, None),
    (20, "Press knurled knob", "Press the knurled knob onto the pin head until it bottoms",
     "arbor press", "1 knurled knob p15208", 30, "10"),
    (30, "Apply thread locker", "Put one drop of thread locker on the tip thread",
     "dispensing syringe", "1 thread locker p15209", 15, "10"),
    (40, "Insert detent ball", "Drop the detent spring and then the detent ball into the cross bore",
     "ball tweezers", "1 detent ball p15210; 1 detent spring p15211", 25, "10"),
    (50, "Stake detent bore", "Stake the rim of the cross bore at three points so the ball cannot fall out",
     "staking punch", None, 35, "40"),
    (60, "Screw on tip nut", "Screw the tip nut onto the thread and tighten it",
     "nut driver", "1 tip nut p15212", 40, "20, 30"),
    (70, "Fit lanyard", "Thread the lanyard through the knob eye and crimp the ferrule",
     "crimping pliers", "1 lanyard p15213; 1 crimp ferrule p15214", 45, "50, 60"),
    (80, "Gauge pin diameter", "Check the pin shank with the go/no-go gauge",
     "go/no-go gauge", None, 20, "70"),
]

THP7_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After")
THP7_ROWS = [
    ("1", "Load pin blank", "Set the pin blank in the collet fixture", "collet fixture",
     "1 pin blank p15207 (base)", "0.5", ""),
    ("2", "Fit detent ball and spring", "Put the detent spring and the detent ball into the cross bore",
     "ball tweezers", "1 detent spring p15211; 1 detent ball p15210", "0.5", "1"),
    ("3", "Stake detent bore", "Stake the bore rim so the ball is held captive", "staking punch",
     "", "1", "2"),
    ("4", "Press T-handle", "Press the T-handle onto the pin head, bar square to the cross bore",
     "handle press", "1 T-handle p15219", "1", "1"),
    ("5", "Fit lanyard", "Loop the lanyard through the T-handle and crimp the ferrule", "crimping pliers",
     "1 lanyard p15213; 1 crimp ferrule p15214", "1.5", "3; 4"),
    ("6", "Pull test", "Hang the spring balance on the T-handle and check the release force",
     "spring balance", "", "1", "5"),
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: gate pin GPN5"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Note: stainless parts only, no steel tools on the pin shank."])
    ws.append([])
    ws.append(list(GPN5_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in GPN5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(orientation="L", format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: T-handle pin THP7", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 9)
    with doc.table(col_widths=(12, 42, 80, 32, 62, 18, 14), text_align="LEFT",
                   first_row_as_headings=True) as table:
        for row in (THP7_HEADER, *THP7_ROWS):
            r = table.row()
            for cell in row:
                r.cell(cell)
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "gpn5-routing.xlsx")
    pdf(DOCS / "thp7-work-instruction.pdf")
