"""Generate the Word and Excel documents of the blind567 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/shl4-assembly.docx (python-docx, heading, a note and numbered paragraphs with After fields,
no times) and docs/oba6-routing.xlsx (openpyxl, a title row above an op-code table, times in seconds as
numbers, a Predecessors column). The Markdown table (mba3) and the numbered plain text (whl7) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SHL4_PARAS = [
    "Clamp lever arm: clamp the stamped lever arm in the lever fixture. Tool: lever fixture. "
    "Part: 1 lever arm p14811 (base).",
    "Press pivot bushing: press the pivot bushing into the eye of the lever arm. Tool: bushing press. "
    "Part: 1 pivot bushing p14812. After: 1.",
    "Fit detent spring: hook the detent spring onto the tab of the lever arm. Tool: spring hook. "
    "Part: 1 detent spring p14813. After: 1.",
    "Insert pivot pin: line the arm up with the deck bracket and push the pivot pin through bushing and bracket. "
    "Tool: pin pusher. Part: 1 pivot pin p14814, 1 deck bracket p14815. After: 2.",
    "Secure E-clip: snap the E-clip into the groove of the pivot pin. Tool: E-clip applicator. "
    "Part: 1 E-clip p14816. After: 3, 4.",
    "Fit handle grip: push the rubber handle grip onto the lever end. Tool: soft-face mallet. "
    "Part: 1 handle grip p14817. After: 5.",
    "Check height notches: move the lever through all height notches and check that the detent clicks in each. "
    "Tool: notch gauge. After: 6.",
]

OBA6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
OBA6_ROWS = [
    (10, "Load adapter body", "Place the forged adapter body in the adapter nest.", "adapter nest",
     "1 forged adapter body p14806 (base)", 15, ""),
    (20, "Press needle bearing", "Press the needle bearing into the hub bore.", "arbor press",
     "1 needle bearing p14807", 40, "10"),
    (30, "Insert spacer sleeve", "Slide the spacer sleeve through the needle bearing.", "sleeve pusher",
     "1 spacer sleeve p14808", 20, "20"),
    (40, "Fit offset plate", "Lay the offset plate on the body flange over the two dowels.", "dowel fixture",
     "1 offset plate p14809", 30, "10"),
    (50, "Torque flange bolts", "Drive the four flange bolts through plate and body to torque.", "torque wrench",
     "4 M8 flange bolts p14805", 55, "30; 40"),
    (60, "Fit retaining ring", "Snap the retaining ring into the groove at the hub end.", "circlip pliers",
     "1 retaining ring p14810", 25, "50"),
    (70, "Runout check", "Measure the axial runout of the blade face with the dial indicator.", "dial indicator",
     "", 50, "60"),
    (80, "Paint mark", "Mark the checked adapter with a dot of paint on the hub.", "paint marker",
     "", 10, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Single-point height adjuster lever SHL4 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the lever fixture clamp before the first piece of the shift.")
    for text in SHL4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind567"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "OBA6"
    ws.append(["Routing sheet: offset blade adapter OBA6"])
    ws.append(OBA6_HEADER)
    for row in OBA6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 34, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "shl4-assembly.docx")
    make_xlsx(DOCS / "oba6-routing.xlsx")
