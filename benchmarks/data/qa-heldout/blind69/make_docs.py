"""Generate the Excel and Word documents of the blind69 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lmd8-routing.xlsx (openpyxl, one sheet, title rows above an op-code step table, times in
seconds) and docs/sth3-assembly.docx (python-docx, heading, a note and one step table, times in minutes).
The Markdown table (csc4) and the numbered plain-text instruction (tta2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LMD8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load deck shell", "Place the steel deck shell upside down in the deck fixture.", "deck fixture",
     "1 deck shell p6621 (base)", 30, ""),
    (20, "Press spindle bearings", "Press both spindle bearings into the spindle housing.", "arbor press",
     "2 spindle bearings p6622", 75, "10"),
    (30, "Insert blade spindle", "Insert the blade spindle through the bearings from below.", "spindle driver",
     "1 blade spindle p6623", 45, "20"),
    (40, "Rivet discharge chute", "Rivet the side discharge chute to the deck flange.", "rivet gun",
     "1 discharge chute p6624; 6 rivets p6625", 60, "10"),
    (50, "Mount blade", "Mount the mulching blade on the spindle and tighten the blade bolt.", "torque driver",
     "1 mulching blade p6626; 1 blade bolt p6627", 50, "30"),
    (60, "Fit height adjuster", "Fit the height adjuster lever on the rear axle bracket and screw it down.",
     "torque driver", "1 height adjuster lever p6628; 4 M5 screws p6605", 55, "40"),
    (70, "Attach wheels", "Attach the four wheels to the axle stubs.", "socket wrench", "4 wheels p6629", 80, "60"),
    (80, "Balance check", "Spin the blade on the balance tester and record the run-out.", "balance tester", "",
     40, "50; 70"),
]

STH3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Seat spool housing", "Seat the spool housing in the assembly fixture.", "assembly fixture",
     "1 spool housing p6641 (base)", "0.5", ""),
    ("2", "Insert line eyelets", "Press the two metal line eyelets into the housing ports.", "eyelet press",
     "2 line eyelets p6642", "1", "1"),
    ("3", "Fit compression spring", "Drop the compression spring onto the centre post.", "spring hook",
     "1 compression spring p6643", "0.5", "1"),
    ("4", "Wind trimmer line", "Wind the two trimmer line lengths onto the spool and set it on the spring.",
     "line winder", "1 spool p6644; 2 trimmer line lengths p6645", "2", "3"),
    ("5", "Close bump knob", "Put the bump knob on and fix it with the retaining screw.", "torque driver",
     "1 bump knob p6646; 1 retaining screw p6647", "1", "2; 4"),
    ("6", "Spin test", "Spin the head at full speed and check the line feed on a bump.", "spin test rig", "",
     "1.5", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: lawn mower deck LMD8"])
    ws.append(["Revision C, 21 in steel deck, side discharge"])
    ws.append([])
    for row in LMD8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("String trimmer head STH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: cut the trimmer line to 3 m lengths before step 4.")
    table = doc.add_table(rows=0, cols=len(STH3_ROWS[0]))
    table.style = "Table Grid"
    for row in STH3_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind69"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lmd8-routing.xlsx")
    make_docx(DOCS / "sth3-assembly.docx")
