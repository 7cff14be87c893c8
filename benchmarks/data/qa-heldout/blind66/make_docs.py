"""Generate the Word and Excel documents of the blind66 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tpb6-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/crb8-routing.xlsx (openpyxl, title line and one step table, times in seconds, no predecessors).
The Markdown table (bkl4) and the numbered plain text (stk7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TPB6_PARAS = [
    "Place base plate: set the toe base plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 toe base plate p6521 (base).",
    "Insert release spring: compress the release spring and insert it in the housing bore. Tool: spring compressor. "
    "Part: 1 release spring p6522. After: 1.",
    "Set toe wings: fit both toe wings on the plate and press the pivot pins through. Tool: pin press. "
    "Part: 2 toe wings p6523, 2 pivot pins p6524. After: 1.",
    "Screw adjustment screw: drive in the DIN adjustment screw until the indicator shows the lowest setting. "
    "Tool: torque driver. Part: 1 DIN adjustment screw p6525. After: 2.",
    "Grease wing pivots: apply grease to both wing pivots. Tool: grease dispenser. After: 3.",
    "Mount housing cover: put the housing cover on and drive in the four screws. Tool: torque driver. "
    "Part: 1 housing cover p6526, 4 M4 screws p6505. After: 4, 5.",
    "Clip anti-friction pad: clip the anti-friction pad under the wings. Tool: assembly fixture. "
    "Part: 1 anti-friction pad p6527. After: 6.",
    "Release check: measure the lateral release torque on the test rig. Tool: release torque tester. After: 7.",
]

CRB8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (1, "Load frame", "Place the forged carabiner frame in the nest", "carabiner nest",
     "1 carabiner frame p6531 (base)", 10),
    (2, "Rivet gate", "Set the gate in the frame nose and press the gate rivet", "arbor press",
     "1 gate p6532; 1 gate rivet p6533", 25),
    (3, "Insert gate spring", "Push the gate spring into the gate bore", "spring tweezers",
     "1 gate spring p6534", 15),
    (4, "Fit locking sleeve", "Slide the twist-lock sleeve with its spring over the gate", "sleeve tool",
     "1 locking sleeve p6535; 1 sleeve spring p6536", 30),
    (5, "Fit retaining ring", "Snap the retaining ring into the gate groove", "circlip pliers",
     "1 retaining ring p6520", 12),
    (6, "Laser mark", "Laser the strength ratings on the spine", "laser marker", "", 40),
    (7, "Proof load test", "Load the carabiner to proof load on the tensile tester", "tensile tester", "", 60),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ski binding toe piece TPB6 — assembly instruction", level=1)
    doc.add_paragraph("Note: release values are set at final inspection, not here.")
    for text in TPB6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind66"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CRB8"
    ws.append(["Routing: auto-locking carabiner CRB8"])
    ws.append([])
    for row in CRB8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tpb6-assembly.docx")
    make_xlsx(DOCS / "crb8-routing.xlsx")
