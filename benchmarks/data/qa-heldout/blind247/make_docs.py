"""Generate the Word and PDF documents of the blind247 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dfa3-assembly.docx (python-docx, heading, note and numbered paragraphs, no times) and
docs/wbx6-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (iec4) and the CSV routing sheet (sfh8, no predecessor column) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DFA3_PARAS = [
    "Lay front cover: place the front cover face down in the cover fixture. Tool: cover fixture. "
    "Part: 1 front cover p2492 (base).",
    "Bond display window: glue the display window into the cover opening. Tool: glue dispenser. "
    "Part: 1 display window p2493. After: 1.",
    "Press light pipe: press the LED light pipe into its boss beside the window. Tool: arbor press. "
    "Part: 1 LED light pipe p2494. After: 1.",
    "Apply keypad: roll the keypad membrane onto the cover face. Tool: gasket roller. "
    "Part: 1 keypad membrane p2495. After: 2, 3.",
    "Fasten display board: set the display board on the cover posts and drive the four screws. Tool: torque driver. "
    "Part: 1 display board p2496, 4 M4 screws p2483. After: 4.",
    "Final inspection: check the window, the light pipe and the keypad for scratches. Tool: inspection lamp. After: 5.",
]

WBX6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp shroud", "Clamp the fan shroud in the shroud fixture", "shroud fixture",
     "1 fan shroud p2497 (base)", "0.5", ""),
    ("2", "Insert dust filter", "Slide the dust filter mat into the shroud frame", "filter tool",
     "1 dust filter p2498", "1", "1"),
    ("3", "Press cable glands", "Press two cable glands into the shroud side wall", "gland wrench",
     "2 cable glands p2481", "1.5", "1"),
    ("4", "Snap filter grille", "Snap the filter grille over the dust filter", "snap fixture",
     "1 filter grille p2499", "0.5", "2; 3"),
    ("5", "Airflow test", "Measure the airflow through the shroud", "anemometer", "", "2", "4"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Inverter front cover DFA3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear clean cotton gloves, the window is not yet protected.")
    for text in DFA3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind247"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: inverter fan shroud WBX6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in WBX6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dfa3-assembly.docx")
    make_pdf(DOCS / "wbx6-work-instruction.pdf")
