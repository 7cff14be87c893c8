"""Generate the Word and PDF documents of the blind673 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hsa2-assembly.docx (python-docx: heading, a note paragraph and numbered
List Number paragraphs; no times and no predecessors, so the steps follow document order)
and docs/alr9-work-instruction.pdf (fpdf2: heading and a ruled step table, times in minutes,
a straight chain of After values). The Markdown table (src5) and the numbered plain-text
instruction (fsa7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HSA2_PARAS = [
    "Seat heel cup: lay the moulded heel cup shell in the anchor fixture, inside facing up. "
    "Tool: anchor fixture. Part: 1 heel cup shell p16575 (base).",
    "Position anchor tabs: place the two anchor tabs against the rear wall of the heel cup. "
    "Tool: anchor fixture. Part: 2 anchor tabs p16576.",
    "Rivet anchor tabs: set two hollow rivets through each tab and the shell. "
    "Tool: rivet press. Part: 4 hollow rivets p16570.",
    "Attach heel strap: loop the heel strap through both anchor tabs and close the hook-and-loop end. "
    "Tool: webbing hook. Part: 1 heel strap p16577.",
    "Fit mounting bolts: push the two carriage bolts through the slots in the heel cup base and run on the lock nuts. "
    "Tool: torque wrench. Part: 2 carriage bolts p16578, 2 nylon lock nuts p16561.",
    "Visual check: inspect the rivet heads and the strap stitching for damage. Tool: inspection lamp.",
]


ALR9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp hold-down bracket", "Clamp the steel hold-down bracket in the roller fixture, axle bore horizontal",
     "roller fixture", "1 hold-down bracket p16579 (base)", "0.5", ""),
    ("2", "Press roller bearings", "Press a ball bearing into each side of the roller wheel hub", "bearing press",
     "1 roller wheel p16564; 2 ball bearings 608-2RS p16562", "1.5", "1"),
    ("3", "Insert axle bolt", "Hold the wheel between the bracket cheeks and push the axle bolt through", "roller fixture",
     "1 axle bolt p16565", "1", "2"),
    ("4", "Tighten lock nut", "Run the lock nut onto the axle bolt and tighten it until the wheel just turns freely",
     "torque wrench", "1 nylon lock nut p16561", "0.5", "3"),
    ("5", "Spin check", "Spin the wheel by hand and check that it runs true without side play", "dial indicator",
     "", "1", "4"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: anti-lift seat roller ALR9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 84, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in ALR9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Heel strap anchor HSA2 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only rivets from the blue bin at this station.")
    for text in HSA2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind673"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hsa2-assembly.docx")
    make_pdf(DOCS / "alr9-work-instruction.pdf")
