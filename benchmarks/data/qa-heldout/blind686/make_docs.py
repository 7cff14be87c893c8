"""Generate the Excel and Word documents of the blind686 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tba27-routing.xlsx (openpyxl: title and note rows above a step table, op codes 10-80,
`Time (s)` as numbers, a `Predecessors` column) and docs/ahl53-assembly.docx (python-docx: a heading,
a note paragraph and a step table, times in minutes, an After column).
The Markdown table (mba62) and the numbered plain-text instruction (dhl41) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBA27_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load adapter hub", "Place the twin adapter hub in the hub nest, flange up.", "hub nest",
     "1 twin adapter hub p16787 (base)", 15, ""),
    (20, "Press upper bearing", "Press the upper ball bearing into the hub bore.", "arbor press",
     "1 ball bearing p16788", 35, "10"),
    (30, "Fit circlip", "Snap the circlip into the groove above the bearing.", "circlip pliers",
     "1 circlip p16789", 20, "20"),
    (40, "Mount blade carrier", "Set the blade carrier on the hub flange over the pins.", "locating pins",
     "1 blade carrier p16790", 25, "10"),
    (50, "Rivet wear plates", "Rivet a wear plate to each carrier arm, three rivets a plate.", "rivet gun",
     "2 wear plates p16791; 6 blind rivets p16792", 70, "40"),
    (60, "Bolt carrier to hub", "Drive the three flange bolts through the carrier into the hub and torque them.",
     "torque wrench", "3 M8 flange bolts p16785", 50, "30; 50"),
    (70, "Balance check", "Hang the adapter on the blade balancer and check it stays level.", "blade balancer",
     "", 60, "60"),
    (80, "Apply warning label", "Stick the rotating-blade warning label on the carrier top.", "hand roller",
     "1 warning label p16793", 10, "70"),
]

AHL53_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Fix lever arm", "Fix the axle lever arm in the lever fixture.", "lever fixture",
     "1 axle lever arm p16799 (base)", "0.5", ""),
    ("2", "Press pivot bushings", "Press a pivot bushing into each side of the arm eye.", "arbor press",
     "2 pivot bushings p16795", "1", "1"),
    ("3", "Rivet detent plate", "Rivet the detent plate to the arm with three rivets.", "rivet gun",
     "1 detent plate p16796; 3 blind rivets p16792", "2", "2"),
    ("4", "Hook return spring", "Hook the return spring between the arm and the axle tab.", "spring hook",
     "1 return spring p16797", "0.5", "1"),
    ("5", "Fit hand grip", "Drive the hand grip onto the handle end of the arm.", "soft mallet",
     "1 hand grip p16798", "0.5", "4"),
    ("6", "Fasten pivot bolt", "Put the pivot bolt with its lock washer through the bushings and tighten it.",
     "torque wrench", "1 M8 flange bolt p16785; 1 lock washer p16784", "1.5", "3; 5"),
    ("7", "Latch test", "Move the arm through every height position and check that the latch engages.",
     "notch gauge", "", "1", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: twin blade adapter TBA27"])
    ws.append(["Note: check rivet heads are flush before balancing."])
    ws.append([])
    for row in TBA27_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Axle height lever AHL53 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the pivot bushings before pressing.")
    table = doc.add_table(rows=0, cols=len(AHL53_ROWS[0]))
    table.style = "Table Grid"
    for row in AHL53_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind686"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tba27-routing.xlsx")
    make_docx(DOCS / "ahl53-assembly.docx")
