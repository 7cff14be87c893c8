"""Generate the Word and Excel documents of the blind159 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lfb3-assembly.docx (python-docx: heading, a note, numbered paragraphs, no times, no
predecessors, so document order) and docs/cwa5-routing.xlsx (openpyxl: title rows and a step table,
times in minutes, predecessors in an After column). The Markdown table (rlk4) and the numbered
plain-text instruction (btc7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LFB3_PARAS = [
    "Mount left side plate: lay the left side plate flat in the block fixture. Tool: block fixture. "
    "Part: 1 left side plate p9460 (base).",
    "Press sheave bearings: press the two ball bearings into the sheave hub. Tool: arbor press. "
    "Part: 1 sheave p9461, 2 ball bearings p9462.",
    "Insert axle: set the sheave on the plate and push the axle through the bearings. Tool: soft-face mallet. "
    "Part: 1 axle p9463.",
    "Fit spacer tubes: slide the four spacer tubes over the plate studs. Tool: block fixture. "
    "Part: 4 spacer tubes p9464.",
    "Close right side plate: set the right side plate on the studs and the axle end. Tool: block fixture. "
    "Part: 1 right side plate p9465.",
    "Bolt block: drive in the four M8 hex bolts and tighten the nyloc nuts. Tool: torque wrench. "
    "Part: 4 M8 hex bolts p9445, 4 M8 nyloc nuts p9446.",
    "Fit rope guard: clip the rope guard over the sheave groove. Tool: ring pliers. "
    "Part: 1 rope guard p9466.",
    "Sheave clearance check: spin the sheave and check the gap to the plates. Tool: feeler gauge.",
]

CWA5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Place bottom plate", "Place the arbor bottom plate in the assembly cradle", "assembly cradle",
     "1 bottom plate p9470 (base)", 0.5, None),
    (2, "Screw in arbor rods", "Screw the two arbor rods into the bottom plate", "rod wrench",
     "2 arbor rods p9471", 2, "1"),
    (3, "Bolt guide shoes", "Bolt the two guide shoes to the bottom plate", "torque wrench",
     "2 guide shoes p9472; 4 M8 hex bolts p9445", 1.5, "1"),
    (4, "Mount top plate", "Set the top plate over the rod ends and run on the two rod nuts", "rod wrench",
     "1 top plate p9473; 2 rod nuts p9474", 1, "2"),
    (5, "Stack spreader plates", "Slide the five spreader plates down the rods", "assembly cradle",
     "5 spreader plates p9475", 2.5, "4"),
    (6, "Attach lift line eye", "Bolt the lift line eye plate to the top plate", "torque wrench",
     "1 eye plate p9476; 1 M8 nyloc nut p9446", 1, "3; 5"),
    (7, "Travel check", "Run the arbor along the T-track and check the guide shoes", "track gauge", None, 3, "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Loft block LFB3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the side plates.")
    for text in LFB3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind159"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: counterweight arbor CWA5"])
    ws.append(["Line set arbor, 6 m travel. Rev. A"])
    ws.append([])
    for row in CWA5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lfb3-assembly.docx")
    make_xlsx(DOCS / "cwa5-routing.xlsx")
