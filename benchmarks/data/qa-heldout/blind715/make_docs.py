"""Generate the Excel and Word documents of the blind715 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psl7-routing.xlsx (openpyxl: title line, then an Op-coded step table, times in seconds, branches
and a join) and docs/wdh5-assembly.docx (python-docx: heading, a note, numbered paragraphs with times in
seconds and minutes). The Markdown table (swh8) and the numbered text (cll4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSL7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load lid shell", "Place the lid shell in the lid fixture, bayonet lugs up", "lid fixture",
     "1 lid shell p17260 (base)", 20, ""),
    (20, "Fit O-ring", "Roll the lid O-ring over the cone into the sealing groove", "O-ring cone",
     "1 lid O-ring p17261", 35, "10"),
    (30, "Press bayonet ring", "Press the bayonet ring onto the shell collar", "arbor press",
     "1 bayonet ring p17262", 40, "10"),
    (40, "Screw in air bleed valve", "Thread the air bleed valve into the top boss and torque it", "torque driver",
     "1 air bleed valve p17263", 45, "20"),
    (50, "Fasten handle", "Set the lid handle across the ring and drive in the four screws", "torque driver",
     "1 lid handle p17264; 4 M4 stainless screws p17265", 60, "30"),
    (60, "Seat viewing window", "Press the viewing window into the dome opening", "window press",
     "1 viewing window p17266", 50, "40; 50"),
    (70, "Leak test", "Pull vacuum on the lid in the test head and watch the decay", "vacuum leak tester",
     "", 90, "60"),
    (80, "Apply label", "Print the product label and stick it on the handle", "label printer",
     "1 product label p17267", 15, "70"),
]

WDH5_PARAS = [
    "Mount hinge base: set the hinge base in the hinge fixture. Tool: hinge fixture. "
    "Part: 1 hinge base p17276 (base). Time: 25 s.",
    "Press bushings: press the two nylon bushings into the base lugs. Tool: arbor press. "
    "Part: 2 nylon bushings p17277. Time: 1 min. After: 1.",
    "Insert door pin: push the door pin through both bushings. Tool: pin pusher. "
    "Part: 1 door pin p17278. Time: 30 s. After: 2.",
    "Fasten door plate: screw the door plate to the base with the three screws. Tool: torque driver. "
    "Part: 1 door plate p17279, 3 M4 stainless screws p17265. Time: 1.5 min. After: 3.",
    "Function check: swing the door through its full travel on the gauge. Tool: swing gauge. "
    "Time: 45 s. After: 4.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PSL7"
    ws.append(["Routing sheet: bayonet strainer lid PSL7"])
    ws.append([])
    for row in PSL7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Weir door hinge WDH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the bushings before pressing.")
    for text in WDH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind715"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "psl7-routing.xlsx")
    make_docx(DOCS / "wdh5-assembly.docx")
