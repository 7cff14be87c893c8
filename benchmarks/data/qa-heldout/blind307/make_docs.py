"""Generate the Word and PDF documents of the blind307 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hjk4-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order) and docs/hjt9-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (clc5) and the numbered text (lcy8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HJK4_PARAS = [
    "Clamp joint housing: clamp the joint housing in the joint fixture. Tool: joint fixture. "
    "Part: 1 joint housing p10473 (base).",
    "Insert ball stud: insert the ball stud into the housing socket. Tool: stud pliers. "
    "Part: 1 ball stud p10474.",
    "Fit friction shells: press the two friction shells around the ball. Tool: shell press. "
    "Part: 2 friction shells p10476.",
    "Screw clamp ring: fit the clamp ring and drive in the three M4 screws. Tool: torque wrench. "
    "Part: 1 clamp ring p10477, 3 M4 screws p10478.",
    "Grease joint: press grease into the ball socket through the lube nipple. Tool: grease gun.",
    "Check swivel torque: measure the swivel torque of the ball stud in both directions. Tool: torque gauge.",
]

HJT9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp articulation bracket", "Clamp the articulation bracket in the joint fixture", "joint fixture",
     "1 articulation bracket p10479 (base)", "0.5", ""),
    ("2", "Press pivot pins", "Press the two pivot pins into the bracket lugs", "pin press",
     "2 pivot pins p10475", "1.5", "1"),
    ("3", "Fit friction shells", "Place a friction shell on each pivot pin", "shell press",
     "2 friction shells p10476", "1", "2"),
    ("4", "Grease pivot bores", "Grease the pivot bores of the bracket", "grease gun", "", "0.5", "1"),
    ("5", "Screw lug covers", "Close the lug slots with the four M4 screws", "torque driver",
     "4 M4 screws p10478", "1", "4"),
    ("6", "Set friction torque", "Adjust the joint friction to the specified torque", "torque gauge",
     "", "2", "3; 5"),
    ("7", "Cycle test", "Articulate the joint 50 times in the cycle tester", "cycle tester", "", "3", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Headrest ball joint HJK4 — assembly instruction", level=1)
    for text in HJK4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind307"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: headrest double-articulated joint HJT9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 80, 30, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HJT9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hjk4-assembly.docx")
    make_pdf(DOCS / "hjt9-work-instruction.pdf")
