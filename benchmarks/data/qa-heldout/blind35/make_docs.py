"""Generate the PDF document of the blind35 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/emr2-work-instruction.pdf (fpdf2: a heading, a note line and a ruled step table with
times in minutes and a predecessor column). The Markdown table (rdm8.md), the CSV routing sheet
(sba6_routing.csv) and the numbered work instruction (kwm3_instruction.txt) in docs/ are written
by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EMR2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Place meter base", "Put the meter base into the assembly nest", "assembly nest",
     "1 meter base p4321 (base)", "0.25", ""),
    ("2", "Fit current transformer", "Slide the current transformer over the busbar and set both in the base",
     "hand press", "1 current transformer p4322; 1 busbar p4323", "1", "1"),
    ("3", "Mount measuring board", "Place the measuring board on the posts of the base", "ESD tweezers",
     "1 measuring board p4324", "0.5", "1"),
    ("4", "Solder CT leads", "Solder the two transformer leads to the measuring board", "soldering iron",
     "", "1.5", "2, 3"),
    ("5", "Fit LCD display", "Clip the LCD display module onto the measuring board", "ESD tweezers",
     "1 LCD display p4325", "0.75", "4"),
    ("6", "Close meter cover", "Put on the transparent cover and tighten the cover screws", "torque screwdriver",
     "1 meter cover p4326; 2 cover screws p4327", "0.5", "5"),
    ("7", "Seal cover", "Thread the sealing wire through the cover screws and crimp the lead seal",
     "sealing pliers", "1 lead seal p4328", "0.25", "6"),
    ("8", "Calibrate meter", "Calibrate the meter against the reference meter at three load points",
     "calibration bench", "", "3", "7"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: DIN rail energy meter EMR2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: calibration records go to the line quality file.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 42, 84, 36, 66, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in EMR2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "emr2-work-instruction.pdf")
