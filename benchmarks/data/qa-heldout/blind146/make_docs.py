"""Generate the PDF document of the blind146 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dva5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (chm4), the CSV routing sheet (bcv2) and the numbered plain-text instruction
(bmb8, no times, no precedence: document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DVA5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp vent housing", "Clamp the vent housing in the vent fixture", "vent fixture",
     "1 vent housing p5190 (base)", "0.5", ""),
    ("2", "Insert membrane", "Place the ePTFE membrane in the housing seat", "membrane tweezers",
     "1 ePTFE membrane p5191", "1", "1"),
    ("3", "Weld membrane", "Ultrasonic weld the membrane rim to the housing", "ultrasonic welder",
     "", "1.5", "2"),
    ("4", "Fit O-ring", "Roll the O-ring into the outer housing groove", "O-ring cone",
     "1 O-ring p5192", "0.5", "1"),
    ("5", "Press vent cap", "Press the vent cap onto the housing until it clicks", "frame press",
     "1 vent cap p5193", "1", "3; 4"),
    ("6", "Leak test", "Pressure decay leak test at 30 kPa", "leak tester", "", "2", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: degassing vent assembly DVA5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DVA5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "dva5-work-instruction.pdf")
