"""Generate the Word and Excel documents of the blind227 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbl2-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/bpl5-routing.xlsx (openpyxl, one sheet with a title and a step table, op codes 10-70, times in s).
The Markdown table (abc3) and the numbered text (snz7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBL2_PARAS = [
    "Mount lever bracket: clamp the lever bracket in the bench vice. Tool: bench vice. "
    "Part: 1 lever bracket p8292 (base).",
    "Fit pivot bush: press the pivot bush into the eye of the bracket. Tool: bush press. "
    "Part: 1 pivot bush p8293. After: 1.",
    "Hook return spring: hook the return spring onto the bracket lug. Tool: spring hook. "
    "Part: 1 return spring p8294. After: 1.",
    "Mount hand lever: set the hand lever on the pivot and put the pivot bolt through. Tool: torque wrench. "
    "Part: 1 hand lever p8295, 1 pivot bolt p8296. After: 2, 3.",
    "Secure split pin: push the split pin through the pivot bolt and bend its legs. Tool: pliers. "
    "Part: 1 split pin p8297. After: 4.",
    "Function test: pull the lever through its full travel and check that it springs back. Tool: pull gauge. "
    "After: 5.",
]

BPL5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp buffer casing", "Clamp the buffer casing upright in the buffer fixture.", "buffer fixture",
     "1 buffer casing p8286 (base)", 25, ""),
    (20, "Insert ring spring stack", "Lower the ring spring stack into the casing.", "spring compressor",
     "1 ring spring stack p8287", 90, "10"),
    (30, "Grease plunger", "Coat the plunger sleeve with buffer grease.", "grease brush",
     "1 buffer grease p8288", 35, "10"),
    (40, "Insert plunger", "Push the plunger into the casing over the spring stack.", "spring compressor",
     "1 buffer plunger p8289", 60, "20; 30"),
    (50, "Fit buffer plate", "Bolt the buffer plate onto the plunger face.", "torque wrench",
     "1 buffer plate p8290; 4 M12 hex bolts p8284", 75, "40"),
    (60, "Rivet wear plate", "Rivet the wear plate to the buffer plate.", "riveting tool",
     "1 wear plate p8291", 50, "50"),
    (70, "Stroke test", "Compress the buffer on the test press and record the stroke.", "buffer test press",
     "", 120, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Handbrake lever HBL2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the lever bracket for burrs before clamping.")
    for text in HBL2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind227"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BPL5"
    ws.append(["Routing sheet: buffer plunger BPL5"])
    ws.append([])
    for row in BPL5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hbl2-assembly.docx")
    make_xlsx(DOCS / "bpl5-routing.xlsx")
