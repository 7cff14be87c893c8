"""Generate the Excel and Word documents of the blind478 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/iml9-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes 10-70,
`Cycle time/s`, `Preceding ops`) and docs/rkc3-assembly.docx (python-docx: a heading, a note paragraph and
unnumbered prose step paragraphs, no times, no predecessors, so the steps follow document order).
The Markdown table (skm6) and the numbered plain-text instruction (tak5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IML9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Load ligature band", "Slide the ligature band onto the forming mandrel.", "ligature mandrel",
     "1 ligature band p13325 (base)", 15, ""),
    (20, "Solder screw barrels", "Solder both screw barrels onto the band ears.", "soldering iron",
     "2 screw barrels p13326", 75, "10"),
    (30, "Tap barrel threads", "Cut the M3 thread through each screw barrel.", "M3 tap", "", 30, "20"),
    (40, "Fit pressure rails", "Clip the two reed pressure rails into the band.", "ligature mandrel",
     "2 pressure rails p13327", 25, "10"),
    (50, "Drive tension screws", "Thread the tension screws through the barrels until they just touch the band.",
     "watchmaker screwdriver", "2 tension screws p13328", 35, "30; 40"),
    (60, "Buff band", "Buff the band to a mirror finish.", "buffing wheel", "", 50, "50"),
    (70, "Pack with cap", "Put the ligature and the mouthpiece cap in the box.", "",
     "1 mouthpiece cap p13329; 1 ligature box p13330", 20, "60"),
]

RKC3_PARAS = [
    "Cradle lower joint: set the lower joint body p13335 in place using the joint cradle. "
    "The lower joint body is the base part.",
    "Fit ring key rod: slide the ring key rod p13336 between the lower posts using parallel pliers.",
    "Drive pivot screws: drive 2 pivot screws p13323 into the posts to hold the rod, using a pivot screwdriver.",
    "Seat ring key pads: float 2 ring key pads p13337 into the pad cups on hot shellac using the pad heater.",
    "Hook needle springs: set 2 needle springs p13322 against the spring catches using a spring hook.",
    "Set adjusting screw: turn in the adjusting screw p13338 until rings and pads close together, "
    "using a watchmaker screwdriver.",
    "Glue silencing corks: glue 4 silencing corks p13339 under the ring arms using the contact glue dispenser.",
    "Leak test: close the rings and check every pad using the leak light.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "IML9"
    ws.append(["Routing sheet: inverted metal ligature IML9"])
    ws.append(["Note: handle the plated band with cotton gloves."])
    ws.append([])
    for row in IML9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Assembly process for ring key cluster RKC3", level=1)
    doc.add_paragraph("Note: wear cotton gloves when handling the plated keys.")
    for text in RKC3_PARAS:
        doc.add_paragraph(text)
    doc.core_properties.author = "blind478"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "iml9-routing.xlsx")
    make_docx(DOCS / "rkc3-assembly.docx")
