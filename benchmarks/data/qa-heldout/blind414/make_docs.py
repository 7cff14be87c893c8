"""Generate the Word and Excel documents of the blind414 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dbb2-assembly.docx (python-docx: heading, a Note paragraph, numbered List Number paragraphs
with After:, no times) and docs/lct7-routing.xlsx (openpyxl: sheet "Routing", a title in A1, a note in A2,
a step table with Op codes 10-80, Time (s) and Preceding ops).
The Markdown table (ceb4) and the numbered plain text (pct9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DBB2_PARAS = [
    "Clamp base plate: clamp the double base plate in the bracket fixture, arms pointing up. "
    "Tool: bracket fixture. Part: 1 double base plate p12254 (base).",
    "Press bearing bushes: press one nylon bearing bush into the front arm and one into the rear arm. "
    "Tool: arbor press. Part: 2 nylon bearing bushes p12241. After: 1.",
    "Rivet spacer arm: rivet the spacer arm to the middle of the base plate. Tool: rivet gun. "
    "Part: 1 spacer arm p12255, 4 blind rivets p12244. After: 1.",
    "Fit idler pins: push an idler pin through each bearing bush. Tool: assembly pliers. "
    "Part: 2 idler pins p12242. After: 2, 3.",
    "Screw wall plate: hold the wall plate against the back of the base plate and drive in the four screws. "
    "Tool: torque driver. Part: 1 wall plate p12256, 4 M4 screws p12247. After: 4.",
    "Check pin play: check both idler pins for axial play with the feeler gauge. Tool: feeler gauge. After: 5.",
]

LCT7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load tensioner housing", "Place the tensioner housing in the tensioner fixture.", "tensioner fixture",
     "1 tensioner housing p12248 (base)", 15, None),
    (20, "Press pivot pin", "Press the pivot pin through the housing bosses.", "arbor press",
     "1 pivot pin p12249", 30, "10"),
    (30, "Fit tension lever", "Put the tension lever on the pivot pin.", "assembly pliers",
     "1 tension lever p12250", 25, "20"),
    (40, "Hook torsion spring", "Hook the torsion spring into the slot of the housing.", "spring hook",
     "1 torsion spring p12251", 35, "10"),
    (50, "Grease spring seat", "Grease the spring seat where the lever rests on the spring.", "grease brush",
     None, 20, "40"),
    (60, "Mount guide wheel", "Set the chain guide wheel on the lever and drive in the two screws.", "torque driver",
     "1 chain guide wheel p12252; 2 M4 screws p12247", 45, "30; 50"),
    (70, "Snap safety cover", "Snap the safety cover over the lever and the wheel.", "snap fixture",
     "1 safety cover p12253", 20, "60"),
    (80, "Tension check", "Pull a chain through the guide wheel and measure the release force.", "force gauge",
     None, 50, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Double blind bracket DBB2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the base plates.")
    for text in DBB2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind414"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: lever chain tensioner LCT7"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Revision: C"
    for i, row in enumerate(LCT7_ROWS):
        ws.append(list(row))
        if i == 0:
            for cell in ws[ws.max_row]:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dbb2-assembly.docx")
    make_xlsx(DOCS / "lct7-routing.xlsx")
