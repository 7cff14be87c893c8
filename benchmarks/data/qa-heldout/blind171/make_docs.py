"""Generate the Word and Excel documents of the blind171 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hsw6-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times, no
predecessors: document order) and docs/bre3-routing.xlsx (openpyxl, a title line and a routing table
with op codes 10-70, times in seconds, preceding ops). The Markdown table (cys4) and the numbered
plain-text steps (mfc2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HSW6_PARAS = [
    "Clamp swivel sleeve: clamp the swivel sleeve in the soft jaws of the vice. Tool: bench vice. "
    "Part: 1 swivel sleeve p8560 (base).",
    "Fit O-rings: roll both O-rings into the grooves of the hose cuff. Tool: O-ring cone. "
    "Part: 1 hose cuff p8562, 2 O-rings p8546.",
    "Grease cuff: coat the O-rings on the cuff with silicone grease. Tool: grease dispenser. "
    "Part: 1 silicone grease p8561.",
    "Insert cuff: press the greased hose cuff into the swivel sleeve. Tool: arbor press.",
    "Fit lock ring: snap the lock ring into the sleeve behind the cuff. Tool: circlip pliers. "
    "Part: 1 lock ring p8563.",
    "Mount wand latch: slide the latch spring and the latch button into the sleeve slot. Tool: latch pusher. "
    "Part: 1 latch button p8564, 1 latch spring p8565.",
    "Swivel check: turn the cuff a full turn by hand and check the seal under vacuum. Tool: leak tester.",
]

BRE3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load end cap housing", "Put the end cap housing in the cap nest", "cap nest",
     "1 end cap housing p8550 (base)", 12, None),
    (20, "Press hub bearing", "Press the hub bearing into the hub bore", "arbor press",
     "1 hub bearing p8551", 28, "10"),
    (30, "Grease bearing", "Put a dab of grease on the bearing face", "grease dispenser",
     "1 bearing grease p8552", 15, "20"),
    (40, "Insert thread guard", "Snap the thread guard ring into the cap rim", "snap fixture",
     "1 thread guard p8553", 18, "10"),
    (50, "Fit stub shaft", "Push the stub shaft through the bearing and fit the circlip", "circlip pliers",
     "1 stub shaft p8554; 1 circlip p8555", 33, "30; 40"),
    (60, "Screw retaining plate", "Fasten the retaining plate with two screws", "pneumatic screwdriver",
     "1 retaining plate p8556; 2 M4 self-tapping screws p8545", 24, "50"),
    (70, "Spin check", "Spin the shaft by hand and check that it runs free", "spin gauge", None, 20, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hose swivel HSW6 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only silicone grease on the O-rings.")
    for text in HSW6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind171"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Brush roll end cap BRE3"])
    ws.append([])
    for row in BRE3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hsw6-assembly.docx")
    make_xlsx(DOCS / "bre3-routing.xlsx")
