"""Generate the Excel and Word documents of the blind439 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lhj5-routing.xlsx (openpyxl: merged title row, a note row, an Op / Preceding ops step
table with numeric times in seconds) and docs/plh6-assembly.docx (python-docx: heading, a note
paragraph, numbered List Number paragraphs with Tool / Part / After fields, no times).
The Markdown routing (tll3) and the numbered plain-text instruction (tsb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LHJ5_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
LHJ5_ROWS = [
    (10, "Load hinge plate", "Lay the outer hinge plate in the hinge fixture, pivot boss up.", "hinge fixture",
     "1 outer hinge plate p12666 (base)", 20, ""),
    (20, "Press hinge bushings", "Press a hinge bushing into each side of the pivot boss.", "pin press",
     "2 hinge bushings p12667", 45, "10"),
    (30, "Insert hinge bolt", "Drive the hinge bolt through both bushings.", "rubber mallet",
     "1 hinge bolt p12668", 30, "20"),
    (40, "Fit detent springs", "Hook the two detent springs into the plate pockets.", "spring pliers",
     "2 detent springs p12670", 35, "10"),
    (50, "Mount locking disc", "Seat the locking disc on the bolt so that its teeth engage the springs.",
     "hinge fixture", "1 locking disc p12669", 40, "30; 40"),
    (60, "Tighten lock nut", "Run the lock nut onto the hinge bolt and tighten it to 25 Nm.", "torque wrench",
     "1 lock nut p12671", 25, "50"),
    (70, "Rivet release knob", "Rivet the release knob onto the locking disc.", "riveting tool",
     "1 release knob p12672; 1 pivot rivet p12664", 50, "60"),
    (80, "Angle lock test", "Swing the joint through all five lock positions and check each one holds.",
     "hinge test rig", "", 60, "70"),
]

PLH6_PARAS = [
    "Clamp leg bracket: clamp the rear leg bracket in the hinge fixture. Tool: hinge fixture. "
    "Part: 1 leg bracket p12673 (base).",
    "Press hinge bushings: press both hinge bushings into the bracket eyes. Tool: pin press. "
    "Part: 2 hinge bushings p12667. After: 1.",
    "Fit spreader arm: lay the spreader arm into the bracket slot. Tool: spreader jig. "
    "Part: 1 spreader arm p12674. After: 1.",
    "Set pivot rivets: set the two pivot rivets through the arm and the bushings. Tool: riveting tool. "
    "Part: 2 pivot rivets p12664. After: 2, 3.",
    "Fit anti-pinch guard: snap the anti-pinch guard over the hinge. Tool: snap fixture. "
    "Part: 1 anti-pinch guard p12675. After: 4.",
    "Fold test: open and fold the hinge through its full travel and check the spreader locks. "
    "Tool: hinge test rig. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "LHJ5"
    ws["A1"] = "Multi-position hinge joint LHJ5 (rev. B)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws["A2"] = "Joint for combination ladders, five lock positions."
    ws.append([])
    ws.append(list(LHJ5_HEADER))
    for cell in ws[4]:
        cell.font = Font(bold=True)
    for row in LHJ5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Step ladder spreader hinge PLH6 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the rivet heads for cracks before releasing the hinge.")
    for text in PLH6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind439"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lhj5-routing.xlsx")
    make_docx(DOCS / "plh6-assembly.docx")
