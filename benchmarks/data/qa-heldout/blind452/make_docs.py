"""Generate the Excel and PDF documents of the blind452 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cfl4-routing.xlsx (openpyxl, one sheet, title and note rows above a step table, times as
text in seconds and minutes) and docs/flx6-work-instruction.pdf (fpdf2, heading and a ruled step
table, no times). The Markdown table (mgl2) and the prose text (ddr3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CFL4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    (1, "Clamp outer frame", "Clamp the outer frame in the frame fixture, outside face down.", "frame fixture",
     "1 outer frame p12880 (base)", "30 s", ""),
    (2, "Fit tunnel liner", "Knock the tunnel liner into the back of the frame until it sits flush.", "rubber mallet",
     "1 tunnel liner p12881", "45 s", "1"),
    (3, "Insert hinge pins", "Press the two hinge pins into the hinge bosses at the top of the frame.", "pin press",
     "2 hinge pins p12882", "1 min", "1"),
    (4, "Hang flap", "Hang the clear flap on the hinge pins and check it swings freely.", "flap jig",
     "1 clear flap p12883", "40 s", "3"),
    (5, "Bond magnet strip", "Glue the magnet strip along the bottom edge of the flap.", "glue gun",
     "1 magnet strip p12884", "1.5 min", "4"),
    (6, "Mount chip reader board", "Screw the microchip reader board into the top housing.", "electric screwdriver",
     "1 chip reader board p12885; 4 self-tapping screws p12886", "2 min", "2"),
    (7, "Fit battery cover", "Snap the battery cover over the reader board compartment.", "cover press",
     "1 battery cover p12887", "35 s", "5; 6"),
    (8, "Function test", "Present a test tag and check that the flap unlocks and locks again.", "microchip tag tester",
     "", "2.5 min", "7"),
]

FLX6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Cut flap blank", "Cut the flap blank from the sheet on the cutting die", "flap cutting die",
     "1 flap blank p12888 (base)", ""),
    ("2", "Punch hinge holes", "Punch the two hinge holes along the top edge", "hole punch", "", "1"),
    ("3", "Rivet weight bar", "Rivet the weight bar along the lower hem", "rivet gun", "1 weight bar p12889", "1"),
    ("4", "Bond magnet strip", "Glue the magnet strip over the weight bar", "glue gun", "1 magnet strip p12884", "3"),
    ("5", "Insert hinge pins", "Press the hinge pins into the punched holes", "pin press", "2 hinge pins p12882", "2"),
    ("6", "Attach brush seal", "Roll the brush seal onto both side edges", "seal roller", "1 brush seal p12897", "4; 5"),
    ("7", "Final inspection", "Lay the flap on the flatness gauge and check it lies flat", "flatness gauge", "", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CFL4"
    ws["A1"] = "Routing: microchip cat flap CFL4"
    ws["A2"] = "Revision B"
    for r, row in enumerate(CFL4_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 60, 22, 48, 10, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: replacement door flap FLX6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 36, 60, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FLX6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cfl4-routing.xlsx")
    make_pdf(DOCS / "flx6-work-instruction.pdf")
