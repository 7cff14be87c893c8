"""Generate the Word and PDF documents of the blind54 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tta2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no precedence:
document order) and docs/psu9-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (stf4) and the CSV routing sheet (obl8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TTA2_PARAS = [
    "Clamp arm casting: clamp the aluminium arm casting in the arm fixture. Tool: arm fixture. "
    "Part: 1 arm casting p5721 (base).",
    "Press hinge bushings: press both hinge bushings into the pivot bore. Tool: arbor press. "
    "Part: 2 hinge bushings p5722.",
    "Insert pivot shaft: slide the pivot shaft through the bushings. Tool: alignment mandrel. "
    "Part: 1 pivot shaft p5723.",
    "Fit friction washers: stack the three friction washers on the shaft end. Tool: washer pliers. "
    "Part: 3 friction washers p5724.",
    "Screw end cap: fit the end cap and drive in the two M4 screws. Tool: torque driver. "
    "Part: 1 end cap p5725, 2 M4 screws p5717.",
    "Install stow stop: snap the stow stop onto the arm root. Tool: snap fixture. "
    "Part: 1 stow stop p5726.",
    "Swing test: swing the arm through deploy and stow and check the detent force. Tool: force gauge.",
]

PSU9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount PSU panel", "Clamp the PSU panel in the panel fixture and lay the anti-rattle pads",
     "panel fixture", "1 PSU panel p5731 (base); 2 anti-rattle pads p5704", "0.5", ""),
    ("2", "Install reading lights", "Set both reading lights in the panel and drive in the four panel screws",
     "torque driver", "2 reading lights p5732; 4 panel screws p5733", "2", "1"),
    ("3", "Fit gasper nozzles", "Press the two gasper nozzles into the air outlets", "nozzle press",
     "2 gasper nozzles p5734", "1", "1"),
    ("4", "Connect wiring harness", "Route the wiring harness and plug it into both reading lights",
     "harness clip tool", "1 wiring harness p5735", "1.5", "2"),
    ("5", "Mount mask door", "Snap the oxygen mask door onto its hinge", "snap fixture",
     "1 mask door p5736", "1", "3; 4"),
    ("6", "Function test", "Power the panel on the PSU test box and check lights and door release",
     "PSU test box", "", "2", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tray table arm TTA2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the casting.")
    for text in TTA2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind54"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: passenger service unit PSU9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PSU9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tta2-assembly.docx")
    make_pdf(DOCS / "psu9-work-instruction.pdf")
