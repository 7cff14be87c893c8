"""Generate the Word and PDF documents of the blind84 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rcl6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no precedence:
document order) and docs/ldl5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (dhr4) and the CSV routing sheet (lbt2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RCL6_PARAS = [
    "Place clamp body: lay the clamp body in the clamp fixture. Tool: clamp fixture. "
    "Part: 1 clamp body p7721 (base).",
    "Insert wedges: drive both wedges into the rope channel. Tool: rubber mallet. Part: 2 wedges p7722.",
    "Fit U-bolts: put the two U-bolts over the channel through the body. Tool: torque wrench. "
    "Part: 2 U-bolts p7723.",
    "Tighten hex nuts: put a washer and a hex nut on every U-bolt leg and tighten them. Tool: torque wrench. "
    "Part: 4 washers p7707, 4 hex nuts p7724.",
    "Attach rope tag: crimp the rope tag onto the clamp body. Tool: tag pliers. Part: 1 rope tag p7725.",
    "Visual check: check wedge seating and thread protrusion with the go/no-go gauge. Tool: go/no-go gauge.",
]

LDL5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount lock base", "Clamp the lock base plate in the lock fixture", "lock fixture",
     "1 lock base p7731 (base)", "0.5", ""),
    ("2", "Fit latch hook", "Press the hook pin through the latch hook into the base", "bearing press",
     "1 latch hook p7732; 1 hook pin p7733", "1", "1"),
    ("3", "Install contact bridge", "Set the safety contact bridge into its carrier", "ESD tweezers",
     "1 contact bridge p7734", "1.5", "1"),
    ("4", "Hang hook spring", "Hang the hook spring between the latch hook and the base", "spring hook",
     "1 hook spring p7735", "0.5", "2"),
    ("5", "Screw lock cover", "Put the lock cover on and drive in the two screws", "torque driver",
     "1 lock cover p7736; 2 M3 screws p7717", "1", "3; 4"),
    ("6", "Electrical safety test", "Check the contact resistance and the hook engagement", "contact tester",
     "", "2", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rope clamp RCL6 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only oil-free wedges.")
    for text in RCL6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind84"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: landing door lock LDL5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LDL5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rcl6-assembly.docx")
    make_pdf(DOCS / "ldl5-work-instruction.pdf")
