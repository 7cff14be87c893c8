"""Generate the Word and PDF documents of the blind231 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sbv3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: steps in document order) and docs/ola6-work-instruction.pdf (fpdf2, heading and a
ruled step table, times in minutes, After column).
The Markdown table (hrs5) and the CSV routing sheet (ftc8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SBV3_PARAS = [
    "Place valve body: set the valve body in the valve fixture with the outlet port up. Tool: valve fixture. "
    "Part: 1 valve body p1393 (base).",
    "Insert diaphragm: lay the diaphragm on the valve seat, bead side down. Tool: seal pick. "
    "Part: 1 diaphragm p1394.",
    "Press O-rings: press the two O-rings into the inlet and outlet grooves. Tool: bushing press. "
    "Part: 2 O-rings p1395.",
    "Fit solenoid coil: set the solenoid coil on the valve body and tighten its two screws. Tool: torque driver. "
    "Part: 1 solenoid coil p1396, 2 M4 screws p1383.",
    "Leak test: pressurise the valve with water at 4 bar and check for drips at the outlet. Tool: leak tester.",
]

OLA6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp arm tube", "Clamp the arm tube in the assembly fixture", "assembly fixture",
     "1 arm tube p1397 (base)", "0.5", ""),
    ("2", "Press pivot bushings", "Press the two pivot bushings into the elbow joint", "bushing press",
     "2 pivot bushings p1381", "1", "1"),
    ("3", "Pull cable harness", "Pull the lamp cable harness through the arm tube", "fish tape",
     "1 cable harness p1399", "2", "1"),
    ("4", "Mount lamp head", "Connect the harness plug and screw the LED lamp head onto the arm", "torque driver",
     "1 LED lamp head p1398", "1.5", "2; 3"),
    ("5", "Light check", "Switch the lamp on and measure the illuminance at 700 mm", "lux meter", "", "1", "4"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cuspidor valve SBV3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the diaphragm free of grease.")
    for text in SBV3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind231"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: operating light arm OLA6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in OLA6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sbv3-assembly.docx")
    make_pdf(DOCS / "ola6-work-instruction.pdf")
