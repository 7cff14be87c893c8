"""Generate the Excel and PDF documents of the blind644 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wtx8-routing.xlsx (openpyxl: a title row above a step table with op codes 10-80,
times in seconds as numbers, predecessors as op codes) and docs/swk5-work-instruction.pdf
(fpdf2: a heading and a ruled step table with step numbers, times in minutes, an After column).
The Markdown table (dsq7) and the numbered plain-text instruction (psn2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WTX8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp tip blank", "Clamp the stainless tip blank in the collet fixture.", "collet fixture",
     "1 tip blank p16087 (base)", 15, ""),
    (20, "Drill steam holes", "Drill the four 1 mm steam holes through the tip face at 30 degrees.", "micro drill unit",
     "", 90, "10"),
    (30, "Cut shank thread", "Tap the M8 internal thread in the tip shank.", "tapping tool",
     "", 40, "10"),
    (40, "Deburr steam holes", "Brush the four steam holes free of burrs from the face side.", "deburring brush",
     "", 25, "20"),
    (50, "Passivate tip", "Dip the tip in the passivation bath, rinse it and let it dry.", "passivation bath",
     "", 120, "30; 40"),
    (60, "Fit tip O-ring", "Roll the tip O-ring into the shank groove and lay the flat gasket on the shank face.",
     "O-ring pick", "1 tip O-ring p16090; 1 flat gasket p16088", 20, "50"),
    (70, "Laser-mark hole count", "Mark 4H and the batch code on the tip flank.", "laser marker",
     "", 15, "50"),
    (80, "Steam test", "Screw the tip onto the test wand and check that all four jets are even.", "steam test rig",
     "", 60, "60; 70"),
]

SWK5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp tip body", "Clamp the tip body in the collet fixture", "collet fixture",
     "1 tip body p16091 (base)", "0.5", ""),
    ("2", "Insert swirl insert", "Push the swirl insert into the tip bore until it stops", "insert press",
     "1 swirl insert p16092", "1", "1"),
    ("3", "Fit tip O-ring", "Roll the tip O-ring onto the shank", "O-ring pick",
     "1 tip O-ring p16090", "0.5", "1"),
    ("4", "Screw adjusting ring", "Screw the adjusting ring over the tip to the end stop", "torque wrench",
     "1 adjusting ring p16093", "1.5", "2"),
    ("5", "Fit detent balls", "Set the two detent balls and the detent spring into the ring bores", "ball pick",
     "2 detent balls p16094; 1 detent spring p16095", "2", "4"),
    ("6", "Tighten locking sleeve", "Screw the locking sleeve over the ring and tighten it", "torque wrench",
     "1 locking sleeve p16096", "1", "5"),
    ("7", "Steam test", "Check the spray pattern at each ring position on the test wand", "steam test rig",
     "", "2", "3; 6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: four-hole steam wand tip WTX8"
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in WTX8_ROWS:
        ws.append(list(row))
    for cell in ws[3]:
        cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 62, 18, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: adjustable steam wand tip SWK5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 30, 66, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SWK5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wtx8-routing.xlsx")
    make_pdf(DOCS / "swk5-work-instruction.pdf")
