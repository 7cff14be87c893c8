"""Generate the PDF document of the blind152 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gcd2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (gsb3), the CSV routing sheet (grc6) and the numbered text (glh5) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GCD2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount drum body", "Clamp the cable drum body on the drum mandrel", "drum mandrel",
     "1 drum body p5693 (base)", "0.5", ""),
    ("2", "Press shaft sleeve", "Press the shaft sleeve into the drum bore", "arbor press",
     "1 shaft sleeve p5694", "1", "1"),
    ("3", "Tighten set screws", "Tighten the two set screws in the hub to lock the sleeve", "hex key",
     "2 set screws p5677", "0.5", "2"),
    ("4", "Crimp cable end", "Crimp the ferrule onto the end of the lift cable", "crimping tool",
     "1 lift cable p5695; 1 cable ferrule p5696", "1.5", "1"),
    ("5", "Wind cable", "Seat the ferrule in the drum slot and wind the cable into the grooves", "cable guide",
     "", "2", "3; 4"),
    ("6", "Snap end cap", "Snap the plastic end cap onto the drum flange", "snap fixture",
     "1 end cap p5697", "0.5", "5"),
    ("7", "Apply drum label", "Stick the left-hand drum label on the flange", "label roller",
     "1 drum label p5698", "0.5", "6"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: cable drum GCD2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in GCD2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "gcd2-work-instruction.pdf")
