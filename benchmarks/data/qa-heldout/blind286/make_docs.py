"""Generate the Word and PDF documents of the blind286 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/kpc2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order) and docs/wsb3-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (spc4) and the CSV routing sheet (tlb6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KPC2_PARAS = [
    "Load swivel housing: set the swivel housing in the caster fixture. Tool: caster fixture. "
    "Part: 1 swivel housing p10135 (base).",
    "Press slew bearing: press the slew bearing into the swivel housing. Tool: bearing press. "
    "Part: 1 slew bearing p10136.",
    "Fit fork: set the caster fork on the slew bearing and fix it with four screws. Tool: torque wrench. "
    "Part: 1 caster fork p10123, 4 M5 screws p10129.",
    "Mount wheel: put the rubber wheel into the fork, push the axle bolt through and tighten the lock nut. "
    "Tool: torque wrench. Part: 1 rubber wheel p10137, 1 axle bolt p10126, 1 lock nut p10127.",
    "Grease bearing: grease the slew bearing through the grease nipple. Tool: grease gun.",
    "Roll check: roll and swivel the caster on the test plate and check for play. Tool: swivel tester.",
]

WSB3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp brake arm", "Clamp the brake arm in the arm fixture", "arm fixture",
     "1 brake arm p10138 (base)", "0.5", ""),
    ("2", "Bond brake pad", "Glue the brake pad onto the arm face and press it", "pad press",
     "1 brake pad p10139", "2", "1"),
    ("3", "Hook return spring", "Hook the return spring between arm and bracket", "spring hook",
     "1 return spring p10130", "1", "1"),
    ("4", "Mount arm on bracket", "Bolt the arm to the caster bracket with two M5 screws", "torque wrench",
     "2 M5 screws p10129", "1.5", "2; 3"),
    ("5", "Set pad gap", "Adjust the pad gap to 1 mm and tighten the lock nut", "feeler gauge",
     "1 lock nut p10127", "1", "4"),
    ("6", "Brake test", "Push the loaded caster and check that the brake holds", "brake tester", "", "2", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Kingpinless caster KPC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the torque wrench calibration sticker before the shift.")
    for text in KPC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind286"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: wheel stop brake WSB3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in WSB3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "kpc2-assembly.docx")
    make_pdf(DOCS / "wsb3-work-instruction.pdf")
