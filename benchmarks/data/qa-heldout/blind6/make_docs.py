"""Write the blind6 held-out documents into docs/ (run from anywhere; needs openpyxl and python-docx).

The Markdown and numbered-list documents are plain text and kept as they are; this script writes the
two office files: the circuit breaker routing workbook and the portafilter work instruction.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"


def workbook() -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Miniature circuit breaker MCB6 (line 3, rev. 2)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    header = ["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"]
    ws.append([])
    ws.append(header)
    for c in ws[3]:
        c.font = Font(bold=True)
    rows = [
        (10, "Place housing base", "Set the moulded housing base into the fixture, terminals facing the operator",
         "assembly fixture", "housing base p2301 (base)", 12, None),
        (20, "Insert bimetal strip", "Insert the bimetal strip into the thermal trip slot",
         "tweezers", "bimetal strip p2302", 18, "10"),
        (30, "Mount magnetic coil", "Mount the magnetic trip coil and its armature on the base",
         "tweezers", "magnetic coil p2303; armature p2304", 25, "10"),
        (40, "Weld contact arm", "Resistance-weld the moving contact to the copper braid of the bimetal",
         "spot welder", "moving contact p2305; copper braid p2306", 30, "20, 30"),
        (50, "Fit arc chute", "Press the arc chute plate stack into its pocket",
         "arbor press", "arc chute p2307", 20, "40"),
        (60, "Install toggle mechanism", "Fit the toggle lever and hook the latch spring",
         "tweezers", "toggle lever p2308; latch spring p2309", 35, "40"),
        (70, "Close housing", "Place the housing cover and set the rivets",
         "riveting machine", "housing cover p2310; 2 hollow rivets p2311", 28, "50, 60"),
        (80, "Trip test", "Check the thermal trip at 1.45 x rated current and the magnetic trip",
         "trip tester", None, 90, "70"),
    ]
    for r in rows:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 26
    ws.column_dimensions["C"].width = 70
    ws.column_dimensions["E"].width = 40
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Line 3 notes: ESD wrist strap required at all stations."
    wb.save(DOCS / "mcb6_routing.xlsx")


def instruction() -> None:
    from docx import Document

    doc = Document()
    doc.add_heading("Espresso portafilter EX8 (rev. B)", level=1)
    doc.add_paragraph("Work instruction WI-114. Applies to the 58 mm commercial portafilter. Wear cut-resistant gloves.")
    rows = [
        ("1", "Press spout insert", "Press the spout insert into the portafilter body", "arbor press",
         "portafilter body p2320 (base); spout insert p2321", "40 s"),
        ("2", "Screw on spout", "Screw the double spout onto the insert hand-tight, then a quarter turn",
         "open-end spanner", "double spout p2322", "25 s"),
        ("3", "Fit handle bolt", "Thread the handle bolt into the body boss", "torque wrench",
         "handle bolt p2323", "20 s"),
        ("4", "Mount handle", "Slide the wooden handle over the bolt, fit the end cap and tighten", "torque wrench",
         "wooden handle p2324; end cap p2325", "1 min"),
        ("5", "Insert spring clip", "Snap the basket retaining spring clip into the groove", "circlip pliers",
         "spring clip p2326", "15 s"),
        ("6", "Place filter basket", "Place the double filter basket into the body", "",
         "double filter basket p2327", "10 s"),
        ("7", "Final inspection", "Check the finish, apply the batch label", "", "batch label p2328", "0:30"),
    ]
    table = doc.add_table(rows=1, cols=6)
    table.style = "Table Grid"
    for cell, text in zip(table.rows[0].cells, ["Step", "Operation", "Description", "Tools", "Parts", "Duration"]):
        cell.text = text
    for r in rows:
        for cell, text in zip(table.add_row().cells, r):
            cell.text = text
    doc.save(DOCS / "WI-114_portafilter.docx")


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook()
    instruction()
