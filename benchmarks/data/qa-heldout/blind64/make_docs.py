"""Generate the PDF document of the blind64 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/vej2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (cec4), the CSV routing sheet (pgr5) and the numbered text (fru7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VEJ2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp ejector body", "Clamp the ejector body in the holding fixture", "holding fixture",
     "1 ejector body p6331 (base)", "0.5", ""),
    ("2", "Press venturi nozzle", "Press the venturi nozzle with its O-ring into the body bore", "arbor press",
     "1 venturi nozzle p6332; 1 O-ring 6x1 p6306", "1.5", "1"),
    ("3", "Insert silencer", "Push the silencer into the exhaust port", "insertion mandrel",
     "1 silencer p6333", "0.5", "2"),
    ("4", "Fit check valve", "Place the check valve disc in the vacuum port", "valve tweezers",
     "1 check valve disc p6334", "1", "1"),
    ("5", "Screw cover plate", "Put the cover plate on and drive in the two screws", "torque driver",
     "1 cover plate p6335; 2 M3 screws p6317", "1", "3; 4"),
    ("6", "Vacuum test", "Connect air at 5 bar and measure the vacuum level at the suction port", "vacuum gauge",
     "", "2", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: vacuum ejector VEJ2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in VEJ2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "vej2-work-instruction.pdf")
