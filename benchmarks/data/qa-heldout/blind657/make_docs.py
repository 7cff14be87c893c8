"""Generate the Word and PDF documents of the blind657 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bbc5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times, no
After: document order) and docs/owg6-work-instruction.pdf (fpdf2, heading and a ruled step table with
op codes 10-70, times in seconds, a Preceding ops column). The Markdown table (cbd3) and the numbered
plain text (ows2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BBC5_PARAS = [
    "Mount carrier plate: clamp the carrier plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 carrier plate p16311 (base).",
    "Rivet pivot bracket: rivet the pivot bracket to the plate with three tubular rivets. Tool: rivet press. "
    "Part: 1 pivot bracket p16312, 3 tubular rivets p16302.",
    "Insert pivot bolt: push the pivot bolt through the bracket and the band eye. Tool: alignment pin. "
    "Part: 1 pivot bolt p16313.",
    "Secure circlip: snap the circlip into the groove of the pivot bolt. Tool: circlip pliers. "
    "Part: 1 circlip p16310.",
    "Hook release spring: hook the release spring between the bracket and the plate. Tool: spring hook. "
    "Part: 1 release spring p16314.",
    "Actuation check: trip the brake lever and check that the band releases freely. Tool: brake test rig.",
]

OWG6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Load gear blank", "Place the worm gear blank in the gear nest", "gear nest",
     "1 worm gear blank p16305 (base)", "15", ""),
    ("20", "Press bronze bushing", "Press the bronze bushing into the gear hub", "arbor press",
     "1 bronze bushing p16306", "35", "10"),
    ("30", "Ream bushing bore", "Ream the bushing bore to size", "hand reamer", "", "40", "20"),
    ("40", "Insert drive pin", "Press the drive pin into the cross hole of the hub", "arbor press",
     "1 drive pin p16307", "25", "10"),
    ("50", "Fit worm shaft", "Slide the worm shaft with both thrust washers into the gear", "shaft guide",
     "1 worm shaft p16308; 2 thrust washers p16309", "45", "30; 40"),
    ("60", "Secure circlip", "Snap the circlip on the shaft end", "circlip pliers", "1 circlip p16310", "20", "50"),
    ("70", "Rotation torque check", "Turn the gear and read the drag torque", "torque gauge", "", "60", "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Brake band carrier BBC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the rivet press guard closed while riveting.")
    for text in BBC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind657"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: oil pump worm gear OWG6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in OWG6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bbc5-assembly.docx")
    make_pdf(DOCS / "owg6-work-instruction.pdf")
