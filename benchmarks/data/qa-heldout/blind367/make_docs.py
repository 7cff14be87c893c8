"""Generate the Excel and Word documents of the blind367 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pab9-routing.xlsx (openpyxl: a title row, then a routing table with op codes 10-70,
Time (s) and Predecessors) and docs/hab4-assembly.docx (python-docx: a heading, a note and Word-numbered
work-instruction paragraphs with Tool:/Part:/After:, no times).
The Markdown table (dcp6) and the prose text (srp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PAB9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
PAB9_ROWS = [
    (10, "Load bracket plate", "Load the bracket plate into the bracket jig, eye to the left.", "bracket jig",
     "1 bracket plate p11466 (base)", 25, ""),
    (20, "Press pivot bushing", "Press the pivot bushing into the eye of the plate.", "arbor press",
     "1 pivot bushing p11467", 40, "10"),
    (30, "Rivet stop block", "Rivet the stop block to the plate edge with two blind rivets.", "rivet gun",
     "1 stop block p11468; 2 blind rivets p11469", 55, "10"),
    (40, "Insert arm shaft", "Slide the arm shaft through the pivot bushing up to the collar.", "bracket jig",
     "1 arm shaft p11470", 35, "20"),
    (50, "Tighten clamp screws", "Run in the four clamp screws and tighten them onto the shaft.", "torque wrench",
     "4 clamp screws p11471", 70, "30, 40"),
    (60, "Drive retaining pin", "Drive a roll pin across the shaft end.", "pin punch",
     "1 roll pin p11464", 30, "50"),
    (70, "Visual inspection", "Compare the rivet heads and the pin seating with the reference sample.",
     "inspection lamp", "", 45, "60"),
]

HAB4_PARAS = [
    "Clamp bracket casting: clamp the bracket casting in the bracket jig. Tool: bracket jig. "
    "Part: 1 bracket casting p11472 (base).",
    "Insert friction pad: push the friction pad into the slot of the casting. Tool: nylon mallet. "
    "Part: 1 friction pad p11473. After: 1.",
    "Mount detent plate: lay the detent plate over the friction pad and fasten it with two clamp screws. "
    "Tool: torque wrench. Part: 1 detent plate p11475, 2 clamp screws p11471. After: 2.",
    "Fit hold-open spring: hook the hold-open spring onto the post of the casting. Tool: spring hook. "
    "Part: 1 hold-open spring p11474. After: 1.",
    "Adjust hold-open angle: turn the adjusting screw in until the arm holds at the set angle. Tool: hex key. "
    "Part: 1 adjusting screw p11476. After: 3, 4.",
    "Function check: swing the arm through its range and confirm that it holds open. Tool: angle gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PAB9"
    ws.append(["Routing sheet: parallel arm bracket PAB9"])
    ws.append([])
    ws.append(list(PAB9_HEADER))
    for row in PAB9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hold-open arm bracket HAB4 — assembly instruction", level=1)
    doc.add_paragraph("Note: the bracket castings come pre-drilled from the machining cell.")
    for text in HAB4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind367"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pab9-routing.xlsx")
    make_docx(DOCS / "hab4-assembly.docx")
