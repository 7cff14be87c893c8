"""Generate the PDF document of the blind403 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hgl9-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (glc4), the CSV routing sheet (fsb7) and the numbered text (srb2) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HGL9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp column tube", "Clamp the column tube in the column fixture", "column fixture",
     "1 column tube p12075 (base)", "0.5", ""),
    ("2", "Insert gas cartridge", "Push the gas cartridge into the column tube", "rod guide",
     "1 gas cartridge p12076", "1", "1"),
    ("3", "Press rod seal", "Press the rod seal over the cartridge rod", "arbor press",
     "1 rod seal p12063", "0.5", "2"),
    ("4", "Fit telescopic cover", "Slide the telescopic dust cover over the column", "cover expander",
     "1 telescopic cover p12077", "1.5", "1"),
    ("5", "Mount release lever", "Set the release lever on the column head and drive in the two screws",
     "torque driver", "1 release lever p12078; 2 M6 screws p12073", "2", "3; 4"),
    ("6", "Release force test", "Pull the release lever and measure the force needed", "force tester", "", "1", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: heavy-duty lift column HGL9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HGL9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "hgl9-work-instruction.pdf")
