"""Generate the Word and Excel documents of the blind575 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dhb52-routing.xlsx (openpyxl: a title line, a routing table with op codes 10-80, seconds, a
Preceding ops column and a Total row) and docs/ckt17-assembly.docx (python-docx: heading, a note, numbered
List Number paragraphs with After fields and no times). The Markdown table (ska31) and the prose
instruction (kmp46) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DHB52_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp lower plate", "Clamp the lower hinge plate in the hinge fixture, knuckles up.", "hinge fixture",
     "1 lower hinge plate p14929 (base)", 25, ""),
    (20, "Press hinge bushings", "Press a flanged bushing into each knuckle of the lower plate.", "arbor press",
     "2 flanged bushings p14930", 40, "10"),
    (30, "Grease knuckles", "Grease the bores of both bushings.", "grease gun",
     "1 lithium grease p14922", 20, "20"),
    (40, "Fit stop block", "Screw the rubber stop block onto the lower plate.", "torque driver",
     "1 stop block p14931; 2 M4 screws p14926", 45, "10"),
    (50, "Join upper plate", "Align the upper hinge plate and push the hinge shaft through all knuckles.",
     "alignment pin", "1 upper hinge plate p14932; 1 hinge shaft p14933", 55, "30"),
    (60, "Secure hinge shaft", "Snap the circlip into the groove at the shaft end.", "circlip pliers",
     "1 circlip p14934", 30, "40, 50"),
    (70, "Mount latch hook", "Bolt the latch hook to the upper plate.", "torque wrench",
     "1 latch hook p14935; 1 M6 bolt p14936", 50, "60"),
    (80, "Cycle test", "Fold and unfold the hinge twenty times on the cycle rig and check for play.",
     "hinge cycle rig", "", 90, "70"),
]

CKT17_PARAS = [
    "Clamp stand frame: clamp the centre stand frame in the stand fixture. Tool: stand fixture. "
    "Part: 1 stand frame p14937 (base).",
    "Press pivot bushings: press one pivot bushing into each frame lug. Tool: arbor press. "
    "Part: 2 pivot bushings p14921. After: 1.",
    "Fit foot pads: push the rubber foot pads onto both frame feet. Tool: rubber mallet. "
    "Part: 2 foot pads p14938. After: 1.",
    "Grease pivot: grease the bores of the pivot bushings. Tool: grease gun. "
    "Part: 1 lithium grease p14922. After: 2.",
    "Mount frame on deck bracket: offer the frame up to the deck bracket and push the pivot bolt through. "
    "Tool: alignment pin. Part: 1 M8 pivot bolt p14924. After: 3, 4.",
    "Hook twin springs: hook both return springs between the frame and the deck bracket. Tool: spring hook. "
    "Part: 2 return springs p14928. After: 5.",
    "Check stand travel: swing the stand down and up and check that it latches in both positions. "
    "Tool: travel gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Work instruction: deck hinge DHB52"
    for r, row in enumerate(DHB52_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    total_row = 3 + len(DHB52_ROWS)
    ws.cell(row=total_row, column=2, value="Total")
    ws.cell(row=total_row, column=6, value=sum(r[5] for r in DHB52_ROWS[1:]))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Centre kickstand CKT17 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the spring hook tip for burrs before the shift.")
    for text in CKT17_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind575"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dhb52-routing.xlsx")
    make_docx(DOCS / "ckt17-assembly.docx")
