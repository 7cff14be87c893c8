"""Generate the PDF document of the blind250 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dcp7-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (swc4) and the numbered plain-text instruction (gcl9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DCP7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp coupler body", "Clamp the forged right-angle coupler body in the assembly fixture",
     "assembly fixture", "1 right-angle coupler body p3086 (base)", "0.5", ""),
    ("2", "Insert T-bolts", "Drop the two T-bolts into the hinge slots", "hinge jig", "2 T-bolts p3083", "1", "1"),
    ("3", "Stamp load class", "Stamp the class B mark and the batch number on the body web", "marking stamp",
     "", "0.5", "1"),
    ("4", "Hang hinge caps", "Hang one hinge cap on each T-bolt", "hinge jig", "2 hinge caps p3084", "1", "2"),
    ("5", "Run on nuts", "Run both flange nuts onto the T-bolts", "nut runner", "2 flange nuts p3085", "1", "3; 4"),
    ("6", "Grease threads", "Brush thread grease over both bolt threads", "grease brush",
     "1 thread grease p3087", "1.5", "5"),
    ("7", "Slip test", "Close the coupler on a pair of test tubes and load it to check it does not slip",
     "slip test rig", "", "2", "6"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: right-angle double coupler DCP7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DCP7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "dcp7-work-instruction.pdf")
