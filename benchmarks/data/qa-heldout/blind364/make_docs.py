"""Generate the Excel and PDF documents of the blind364 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sgd4-routing.xlsx (openpyxl: title and note rows above a step table with op codes 10-70,
times in seconds, a Total row) and docs/rkg3-work-instruction.pdf (fpdf2: title and a ruled step table,
times in minutes). The Markdown table (hkb5) and the prose text (bhb9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SGD4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Position guard shell", "Place the guard shell on the guard fixture, opening up.", "guard fixture",
     "1 guard shell p11432 (base)", 20, ""),
    (20, "Bolt retaining bar", "Bolt the rope retaining bar across the shell opening.", "torque wrench",
     "1 rope retaining bar p11433; 2 M16 hex bolts p11429", 60, "10"),
    (30, "Fit edge strip", "Roll the rubber edge strip onto the shell rim all round.", "edge strip roller",
     "1 rubber edge strip p11434", 45, "10"),
    (40, "Rivet hinge", "Rivet the cover hinge to the side of the shell.", "rivet gun",
     "1 cover hinge p11435", 35, "20"),
    (50, "Hang inspection cover", "Hang the inspection cover on the hinge and close its latch.", "",
     "1 inspection cover p11436", 25, "30; 40"),
    (60, "Apply warning label", "Stick the keep-hands-clear label on the inspection cover.", "",
     "1 warning label p11437", 15, "50"),
    (70, "Check rope clearance", "Measure the gap between guard and rope groove with a feeler gauge.", "feeler gauge",
     "", 40, "60"),
]

RKG3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp keeper bracket", "Clamp the keeper bracket in the guard fixture", "guard fixture",
     "1 keeper bracket p11439 (base)", "0.5", ""),
    ("2", "Press roller bearings", "Press a roller bearing into each end of the keeper roller", "bearing press",
     "1 keeper roller p11438; 2 roller bearings p11422", "1.5", "1"),
    ("3", "Bolt keeper roller", "Bolt the keeper roller between the bracket arms", "ratchet spanner",
     "2 M16 hex bolts p11429", "2", "2"),
    ("4", "Fit edge strip", "Roll the rubber edge strip onto the bracket lip", "edge strip roller",
     "1 rubber edge strip p11434", "1", "1"),
    ("5", "Set roller gap", "Shim the bracket until the roller clears the rope by the gauge gap", "feeler gauge",
     "", "2.5", "3; 4"),
    ("6", "Apply warning label", "Stick the warning label on the bracket face", "",
     "1 warning label p11437", "0.5", "5"),
    ("7", "Spin check", "Turn the keeper roller by hand and check that it runs freely", "", "", "1", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "SGD4"
    ws["A1"] = "Routing sheet: sheave guard SGD4"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: wear cut-resistant gloves when handling the guard shell."
    for r, row in enumerate(SGD4_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    total_row = 4 + len(SGD4_ROWS)
    ws.cell(row=total_row, column=2, value="Total")
    ws.cell(row=total_row, column=6, value=sum(row[5] for row in SGD4_ROWS[1:]))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: rope keeper guard RKG3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 84, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in RKG3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sgd4-routing.xlsx")
    make_pdf(DOCS / "rkg3-work-instruction.pdf")
