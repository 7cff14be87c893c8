"""Generate the PDF document of the blind168 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ptl8-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (gfl4), the CSV routing sheet (ccr6) and the numbered plain-text instruction
(cdd3, no times, no predecessors: document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PTL8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp latch body", "Clamp the latch body in the latch fixture", "latch fixture",
     "1 latch body p8170 (base)", "0.5", ""),
    ("2", "Insert plunger", "Press the plunger into the latch bore", "pin press",
     "1 plunger p8171", "1", "1"),
    ("3", "Fit compression spring", "Set the compression spring behind the plunger", "spring hook",
     "1 compression spring p8172", "0.5", "2"),
    ("4", "Fit heart cam", "Place the heart cam in its pocket and insert the guide pin", "tweezers",
     "1 heart cam p8173; 1 guide pin p8174", "1.5", "1"),
    ("5", "Screw rear cover", "Put the rear cover on and drive in the two screws", "torque driver",
     "1 rear cover p8175; 2 M3 screws p8177", "1", "3; 4"),
    ("6", "Fit plunger buffer", "Press the rubber buffer onto the plunger tip", "buffer press",
     "1 rubber buffer p8166", "0.5", "5"),
    ("7", "Release test", "Push the latch 50 times on the release tester and check it springs out every time",
     "release tester", "", "2", "6"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: push-to-open latch PTL8", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PTL8_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "ptl8-work-instruction.pdf")
