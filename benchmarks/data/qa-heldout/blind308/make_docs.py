"""Generate the Word and PDF documents of the blind308 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ecx2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
precedence: steps run in document order) and docs/sbu3-work-instruction.pdf (fpdf2, heading and a
ruled step table, times in minutes). The Markdown table (sdx4) and the CSV routing sheet (mcx7) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ECX2_PARAS = [
    "Load end clamp body: place the end clamp body in the clamp fixture, open side up. Tool: clamp fixture. "
    "Part: 1 end clamp body p10496 (base).",
    "Fit end cap: knock the plastic end cap onto the open end of the body. Tool: rubber mallet. "
    "Part: 1 end cap p10497.",
    "Insert bolt and slot nut: put the bolt through the body and run the slot nut on two turns. "
    "Tool: nut runner. Part: 1 M8 stainless bolt p10493, 1 slot nut p10494.",
    "Crimp bonding strap: crimp the bonding strap lug under the bolt head. Tool: crimping pliers. "
    "Part: 1 bonding strap p10498.",
    "Continuity check: measure the resistance from the strap to the clamp body. Tool: continuity tester.",
]

SBU3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp brake housing", "Clamp the brake housing in the brake fixture", "brake fixture",
     "1 brake housing p10487 (base)", "0.5", ""),
    ("2", "Stack friction discs", "Stack the three friction discs on the hub splines", "disc guide",
     "3 friction discs p10488", "1.5", "1"),
    ("3", "Insert compression springs", "Set the six compression springs into the spring bores", "spring fork",
     "6 compression springs p10489", "1", "1"),
    ("4", "Mount brake cover", "Place the cover over discs and springs and drive in the four M10 bolts",
     "torque wrench", "1 brake cover p10490; 4 M10 bolts p10485", "2", "2; 3"),
    ("5", "Lubricate splines", "Grease the output splines of the hub", "grease gun", "", "0.5", "4"),
    ("6", "Release test", "Apply 24 V to the coil and check that the brake releases", "brake test rig", "", "3", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rail grounding clamp ECX2 — assembly instruction", level=1)
    doc.add_paragraph("Work the steps in the order given.")
    for text in ECX2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind308"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: slew brake unit SBU3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 80, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SBU3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ecx2-assembly.docx")
    make_pdf(DOCS / "sbu3-work-instruction.pdf")
