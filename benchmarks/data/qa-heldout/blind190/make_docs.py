"""Generate the Word and PDF documents of the blind190 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fhc2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/ook3-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (skg4) and the CSV routing sheet (crk8) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FHC2_PARAS = [
    "Clamp head joint: clamp the head joint tube in the lathe collet. Tool: collet chuck. "
    "Part: 1 head joint tube p7092 (base).",
    "Insert head cork: push the head cork and the stopper plate into the tube. Tool: cork pusher. "
    "Part: 1 head cork p7093, 1 stopper plate p7094.",
    "Fit crown screw: thread the crown screw rod into the stopper plate. Tool: screwdriver. "
    "Part: 1 crown screw rod p7095.",
    "Screw on crown: put the two felt washers on the rod and screw the crown cap down. Tool: crown wrench. "
    "Part: 1 crown cap p7096, 2 felt washers p7097.",
    "Set cork position: check the cork position against the mark on the cleaning rod. Tool: cleaning rod gauge.",
    "Leak test: blow through the head joint and check the cork seal. Tool: leak light.",
]

OOK3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp key arm", "Clamp the octave key arm in the key vise", "key vise",
     "1 octave key arm p7098 (base)", "0.5", ""),
    ("2", "Solder key cup", "Solder the key cup onto the end of the arm", "soldering torch",
     "1 key cup p7099; 1 silver solder rod p7082", "2", "1"),
    ("3", "Glue cork bumper", "Glue the cork bumper under the arm foot", "glue applicator",
     "1 cork bumper p7085", "1", "1"),
    ("4", "Install flat spring", "Rivet the flat spring to the underside of the arm", "spring hook",
     "1 flat spring p7089", "1.5", "2"),
    ("5", "Mount key", "Set the key on its posts and drive in both pivot screws", "screwdriver",
     "2 pivot screws p7090", "1", "3; 4"),
    ("6", "Regulate venting", "Set the vent opening with the feeler gauge", "feeler gauge", "", "0.5", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Flute head joint crown FHC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the head joint tube with cotton gloves only.")
    for text in FHC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind190"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: oboe octave key OOK3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in OOK3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fhc2-assembly.docx")
    make_pdf(DOCS / "ook3-work-instruction.pdf")
