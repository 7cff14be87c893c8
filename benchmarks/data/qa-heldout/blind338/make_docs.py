"""Generate the Excel and PDF documents of the blind338 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rbs3-routing.xlsx (openpyxl: merged title row, one step table with op codes 10-70,
times in seconds, no predecessor column, so document order) and docs/pzs8-work-instruction.pdf
(fpdf2: heading, a note line and a ruled step table with an After column and no times).
The Markdown table (ogt5) and the numbered plain text (cts2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RBS3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (10, "Load saddle body", "Place the saddle body in the saddle vise, slot up.", "saddle vise",
     "1 saddle body p10992 (base)", 20),
    (20, "Ream axle bore", "Ream the axle bore through both cheeks of the saddle.", "hand reamer", "", 30),
    (30, "Insert roller axle", "Hold the roller wheel in the slot and press the roller axle through it.",
     "arbor press", "1 roller axle p10993; 1 roller wheel p10994", 40),
    (40, "Fit intonation screw", "Slip the compression spring on the intonation screw and thread it into the saddle.",
     "torque screwdriver", "1 intonation screw p10995; 1 compression spring p10996", 35),
    (50, "Set height screws", "Drive the two height screws into the saddle feet.", "hex key",
     "2 height screws p10997", 30),
    (60, "Oil roller", "Put one drop of light oil on each end of the roller axle.", "oil pen", "", 15),
    (70, "Roll check", "Roll the wheel with a fingertip and check it runs free without side play.",
     "inspection loupe", "", 25),
]

PZS8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp saddle blank", "Clamp the bone saddle blank in the saddle vise", "saddle vise",
     "1 bone saddle blank p10998 (base)", ""),
    ("2", "Sand top radius", "Sand the 16 in top radius on the blank", "radius sanding block", "", "1"),
    ("3", "Bond piezo strip", "Glue the piezo strip to the underside of the saddle", "bonding clamp",
     "1 piezo strip p10999", "1"),
    ("4", "Solder lead wire", "Solder the shielded lead wire to the piezo strip tab", "soldering iron",
     "1 lead wire p10986", "3"),
    ("5", "Polish saddle top", "Polish the top of the saddle to a gloss", "polishing wheel", "", "2"),
    ("6", "Fit height shim", "Glue the maple height shim under the piezo strip", "bonding clamp",
     "1 height shim p10990", "4"),
    ("7", "Signal test", "Tap the saddle in the test bridge and check the pickup signal", "oscilloscope", "",
     "5; 6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: roller bridge saddle RBS3"
    ws.merge_cells("A1:F1")
    for r, row in enumerate(RBS3_ROWS, start=3):
        for c, val in enumerate(row, start=1):
            if val != "":
                ws.cell(row=r, column=c, value=val)
    for col, width in zip("ABCDEF", (6, 22, 70, 20, 50, 10)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind338"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: piezo bridge saddle PZS8", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: handle the piezo strip by its edges only.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 40, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PZS8_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rbs3-routing.xlsx")
    make_pdf(DOCS / "pzs8-work-instruction.pdf")
