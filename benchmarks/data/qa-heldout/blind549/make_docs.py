"""Generate the Word and Excel documents of the blind549 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hhs7-routing.xlsx (openpyxl, sheet "Routing", a title line above the step table, op codes
10-80, times in seconds, Preceding ops) and docs/bic2-assembly.docx (python-docx, heading, a note
paragraph and numbered paragraphs, no times, no predecessors: document order).
The Markdown table (bec3) and the numbered plain-text document (wsc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HHS7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp swivel body", "Clamp the swivel body in the swivel fixture, hose side up.", "swivel fixture",
     "1 swivel body p14507 (base)", 12, ""),
    (20, "Fit O-rings", "Roll both O-rings into the grooves of the swivel body.", "O-ring cone",
     "2 O-rings p14508", 35, "10"),
    (30, "Grease O-rings", "Brush a thin film of silicone grease over the O-rings.", "grease brush",
     "1 silicone grease p14509", 20, "20"),
    (40, "Press sleeve bushing", "Press the sleeve bushing into the hose cuff.", "bearing press",
     "1 hose cuff p14510; 1 sleeve bushing p14511", 45, "10"),
    (50, "Join cuff to body", "Push the hose cuff onto the swivel body until it clicks.", "swivel fixture",
     "", 30, "30; 40"),
    (60, "Snap locking ring", "Snap the locking ring over the joint of cuff and body.", "circlip pliers",
     "1 locking ring p14512", 18, "50"),
    (70, "Fix anti-twist tab", "Put the anti-twist tab on the cuff and drive in one screw.", "torque driver",
     "1 anti-twist tab p14513; 1 self-tapping screw p14506", 28, "60"),
    (80, "Vacuum leak test", "Close the ends and run the vacuum decay test.", "vacuum leak tester",
     "", 60, "70"),
]

BIC2_PARAS = [
    "Place idler cap shell: put the idler cap shell in the cap nest, open side up. Tool: cap nest. "
    "Part: 1 idler cap shell p14514 (base).",
    "Press bearing: press the ball bearing into the bore of the shell. Tool: bearing press. "
    "Part: 1 ball bearing p14501.",
    "Insert felt washer: lay the felt washer over the bearing. Tool: assembly tweezers. "
    "Part: 1 felt washer p14502.",
    "Fit idler pin: push the idler pin through the bearing from the open side. Tool: arbor press. "
    "Part: 1 idler pin p14515.",
    "Snap retaining clip: snap the retaining clip into the groove of the idler pin. Tool: circlip pliers. "
    "Part: 1 retaining clip p14504.",
    "Check end play: measure the axial play of the idler pin between clip and bearing. Tool: feeler gauge.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: handle hose swivel HHS7"])
    ws.append([])
    for row in HHS7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Brush roll idler cap BIC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the felt washers with clean gloves only.")
    for text in BIC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind549"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hhs7-routing.xlsx")
    make_docx(DOCS / "bic2-assembly.docx")
