"""Generate the PDF document of the blind245 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cha6-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (wbk4), the CSV routing sheet (csh8) and the numbered text (dbl2) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CHA6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load wheel hub", "Place the wheel hub on the hub fixture", "hub fixture",
     "1 wheel hub p2297 (base)", "0.5", ""),
    ("2", "Press hub bearings", "Press a sealed bearing into each side of the hub", "bearing press",
     "2 hub bearings p2298", "1.5", "1"),
    ("3", "Fit PU tyre", "Stretch the PU tyre over the hub rim", "tyre lever",
     "1 PU tyre p2299", "2", "1"),
    ("4", "Press dust caps", "Press a dust cap over each bearing", "bearing press",
     "2 dust caps p2292", "1", "2"),
    ("5", "Runout check", "Spin the wheel on the balancer and check the runout", "wheel balancer",
     "", "1.5", "3; 4"),
    ("6", "Stamp lot number", "Stamp the lot number on the hub face", "hand stamp", "", "0.5", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: caster hub assembly CHA6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in CHA6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "cha6-work-instruction.pdf")
