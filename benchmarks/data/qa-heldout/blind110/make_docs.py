"""Generate the Word and PDF documents of the blind110 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fhx2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/pdb3-work-instruction.pdf (fpdf2, heading and a ruled step
table, times in minutes). The Markdown table (gtp4) and the CSV routing sheet (reb5) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FHX2_PARAS = [
    "Load base: place the fuse holder base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 holder base p9721 (base).",
    "Insert fuse clips: press both fuse clips into the base pockets. Tool: insertion press. "
    "Part: 2 fuse clips p9722.",
    "Rivet cable terminals: rivet one cable terminal to each fuse clip. Tool: riveting press. "
    "Part: 2 cable terminals p9723, 2 rivets p9724.",
    "Solder indicator LED: solder the blown-fuse indicator LED across the two clips. Tool: soldering iron. "
    "Part: 1 indicator LED p9725.",
    "Mount fuse carrier: hinge the fuse carrier into the base until it clicks. Tool: assembly fixture. "
    "Part: 1 fuse carrier p9726.",
    "Insulation test: apply the test voltage between the clips and the rail foot. Tool: hipot tester.",
]

PDB3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp insulating base", "Clamp the insulating base in the block fixture", "block fixture",
     "1 insulating base p9731 (base)", "0.5", ""),
    ("2", "Press busbar", "Press the copper busbar into the base channel", "busbar press",
     "1 copper busbar p9732", "1.5", "1"),
    ("3", "Tighten busbar screws", "Drive the four busbar screws to torque", "torque driver",
     "4 M4 screws p9733", "2", "2"),
    ("4", "Press tunnel terminals", "Press the six tunnel terminals into the outlet row", "busbar press",
     "6 tunnel terminals p9734", "1", "1"),
    ("5", "Snap cover", "Snap the transparent cover over the busbar and the terminals", "snap fixture",
     "1 transparent cover p9735", "0.5", "3; 4"),
    ("6", "Label outlets", "Stick the outlet marker strip on the cover", "label printer",
     "1 marker strip p9736", "0.5", "5"),
    ("7", "Continuity check", "Check continuity from the feed terminal to every outlet", "continuity tester",
     "", "2", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fuse holder FHX2 — assembly instruction", level=1)
    doc.add_paragraph("Work through the steps in the order given.")
    for text in FHX2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind110"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: power distribution block PDB3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PDB3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fhx2-assembly.docx")
    make_pdf(DOCS / "pdb3-work-instruction.pdf")
