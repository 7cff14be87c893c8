"""Generate the Word and Excel documents of the blind310 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/srl7-assembly.docx (python-docx, heading and numbered paragraphs, no times, After: references)
and docs/twc8-routing.xlsx (openpyxl, one step table, times in seconds, no predecessor column: document order).
The Markdown table (hbc2) and the numbered plain-text instruction (srq5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SRL7_PARAS = [
    "Clamp latch housing: clamp the latch housing in the latch fixture, bolt channel up. Tool: latch fixture. "
    "Part: 1 latch housing p10532 (base).",
    "Insert latch bolt: slide the latch bolt into the bolt channel. Tool: bolt pusher. "
    "Part: 1 latch bolt p10533. After: 1.",
    "Fit return spring: hook the return spring between the bolt and the housing post. Tool: spring hook. "
    "Part: 1 return spring p10534. After: 2.",
    "Press pivot pin: press the pivot pin into the housing bore. Tool: arbor press. "
    "Part: 1 pivot pin p10535. After: 1.",
    "Mount release lever: set the release lever on the pivot pin and drive in the two screws. Tool: torque driver. "
    "Part: 1 release lever p10536, 2 M5 screws p10528. After: 3, 4.",
    "Snap cover cap: snap the cover cap over the housing. Tool: latch fixture. "
    "Part: 1 cover cap p10537. After: 5.",
    "Latch function test: pull the lever with the force gauge and check that the bolt springs back. "
    "Tool: force gauge. After: 6.",
]

TWC8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (1, "Place caster stem", "Put the threaded stem in the caster fixture", "caster fixture",
     "1 threaded stem p10529 (base)", 15),
    (2, "Press swivel bearing", "Press the swivel bearing onto the stem collar", "bearing press",
     "1 swivel bearing p10521", 35),
    (3, "Fit twin wheels", "Knock the two wheel halves onto the axle boss", "rubber mallet",
     "2 twin wheel halves p10530", 40),
    (4, "Drive axle bolt", "Push the axle bolt through both wheels and tighten the lock nut", "torque wrench",
     "1 axle bolt p10525; 1 lock nut p10526", 30),
    (5, "Clip thread guards", "Clip a thread guard over each wheel side", "snap fixture",
     "2 thread guards p10531", 20),
    (6, "Roll test", "Roll the caster on the test rig and listen for noise", "caster test rig", "", 60),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Side-rail latch SRL7 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the latch bolts free of grease.")
    for text in SRL7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind310"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TWC8"
    ws.append(["Routing sheet: twin-wheel bed caster TWC8"])
    ws.append([])
    for row in TWC8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "srl7-assembly.docx")
    make_xlsx(DOCS / "twc8-routing.xlsx")
