"""Generate the PDF document of the blind667 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wrv5-work-instruction.pdf (fpdf2, heading, a note line and a ruled step table, times in minutes).
The Markdown table (plk4), the CSV routing sheet (srv8) and the prose text (piv2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WRV5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp weight body", "Clamp the stainless weight body in the weight fixture", "weight fixture",
     "1 weight body p16479 (base)", "0.5", ""),
    ("2", "Press vent pin", "Press the vent pin into the centre bore of the body", "arbor press",
     "1 vent pin p16468", "1", "1"),
    ("3", "Insert steel ball", "Drop the steel ball onto the vent pin seat", "ball tweezers",
     "1 steel ball p16469", "0.5", "2"),
    ("4", "Fit counterweight ring", "Press the counterweight ring onto the body collar", "arbor press",
     "1 counterweight ring p16475", "1", "1"),
    ("5", "Tighten ring screws", "Drive the two screws through the ring into the body", "torque driver",
     "2 M4 screws p16463", "1.5", "3; 4"),
    ("6", "Release pressure check", "Set the weight on the test nozzle and record the lift-off pressure",
     "pressure test rig", "", "2", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pressure release weight WRV5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: weigh every tenth body before assembly.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 42, 82, 34, 58, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in WRV5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "wrv5-work-instruction.pdf")
