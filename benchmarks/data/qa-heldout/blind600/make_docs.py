"""Generate the Excel and Word documents of the blind600 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/nsk27-routing.xlsx (openpyxl: a title row, a blank row, a routing table with op codes
10-80, numeric seconds in a "Cycle time/s" column and a Predecessors column) and
docs/pgt4-work-instruction.docx (python-docx: a heading, a note paragraph and Word-numbered step
paragraphs with After fields and no times).
The Markdown table (ltg61) and the numbered plain-text steps (rns53) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NSK27_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Predecessors")
NSK27_ROWS = [
    (10, "Clamp socket body", "Clamp the socket body in the socket fixture, bore facing up.",
     "socket fixture", "1 socket body p15350 (base)", 20, ""),
    (20, "Insert locking balls", "Drop one locking ball into each of the six radial holes.",
     "ball loader", "6 locking balls p15351", 35, "10"),
    (30, "Fit sleeve spring", "Slide the sleeve spring over the body against the shoulder.",
     "spring mandrel", "1 sleeve spring p15352", 25, "20"),
    (40, "Fit bore O-ring", "Roll the O-ring into the groove inside the socket bore.",
     "O-ring pick", "1 O-ring 10x2 p15342", 30, "10"),
    (50, "Press on locking sleeve", "Press the locking sleeve over the balls and the spring until it stops.",
     "arbor press", "1 locking sleeve p15353", 40, "30; 40"),
    (60, "Snap retaining ring", "Snap the retaining ring into the groove in front of the sleeve.",
     "circlip pliers", "1 retaining ring p15354", 20, "50"),
    (70, "Pull test", "Plug a test nozzle in and pull it to check that the balls lock.",
     "pull tester", "", 45, "60"),
    (80, "Leak test", "Pressurise the socket with a nozzle plugged in and check the bore seal for leaks.",
     "high-pressure test rig", "", 60, "70"),
]

PGT4_PARAS = [
    "Clamp grip body: clamp the pistol grip body in the housing fixture. Tool: housing fixture. "
    "Part: 1 pistol grip body p15349 (base).",
    "Mount trigger lever: set the trigger lever in the grip and press the pivot pin through both lugs. "
    "Tool: pin press. Part: 1 trigger lever p15344, 1 pivot pin p15345. After: 1.",
    "Hook return spring: hook the return spring between the trigger lever and the grip post. Tool: spring hook. "
    "Part: 1 return spring p15359. After: 2.",
    "Fit safety catch: snap the safety catch into the slot behind the trigger lever. Tool: catch pliers. "
    "Part: 1 safety catch p15346. After: 2.",
    "Close grip: fold the grip shell shut and drive in the four housing screws. Tool: torque driver. "
    "Part: 4 housing screws p15348. After: 3, 4.",
    "Function test: pull the trigger twenty times and check that the lever springs back and the catch locks it. "
    "Tool: trigger cycle tester. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Quick-connect nozzle socket NSK27"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    ws.append(list(NSK27_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in NSK27_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 22, 30, 13, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pistol grip trigger PGT4 — work instruction", level=1)
    doc.add_paragraph("Note: check that the trigger lever moves freely before closing the grip.")
    for text in PGT4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind600"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "nsk27-routing.xlsx")
    make_docx(DOCS / "pgt4-work-instruction.docx")
