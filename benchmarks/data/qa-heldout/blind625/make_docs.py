"""Generate the PDF document of the blind625 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pcs5-work-instruction.pdf (fpdf2, heading, a note line and a ruled step table, times in minutes).
The Markdown table (hpm7), the CSV routing sheet (des4) and the numbered text (hnm3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PCS5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Seat stake body", "Seat the PC stake body in the welding nest, inlet socket up", "welding nest",
     "1 PC stake body p15777 (base)", "0.25", ""),
    ("2", "Insert diaphragm", "Lay the silicone diaphragm flat on the emitter seat", "diaphragm tweezers",
     "1 silicone diaphragm p15778", "0.5", "1"),
    ("3", "Weld emitter cover", "Weld the emitter cover over the diaphragm", "ultrasonic welder",
     "1 emitter cover p15779", "0.25", "2"),
    ("4", "Press in barb connector", "Press the barbed connector into the inlet socket", "barb inserter",
     "1 barbed connector p15770", "0.5", "1"),
    ("5", "Flow test", "Measure the drip rate at 1 bar and at 2 bar", "flow test bench", "", "1", "3; 4"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pressure-compensating emitter stake PCS5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: check the welder sonotrode for wear at every shift start.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 80, 34, 58, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PCS5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "pcs5-work-instruction.pdf")
