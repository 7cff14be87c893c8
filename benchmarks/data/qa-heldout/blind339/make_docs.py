"""Generate the PDF and Excel documents of the blind339 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pfb6-work-instruction.pdf (fpdf2: title, a note line and a ruled step table with op codes
10-80, times in seconds, predecessors by op code) and docs/pms2-routing.xlsx (openpyxl: merged title row,
blank row, step table with times in minutes as numbers). The Markdown table (tbb3) and the prose
text (dms9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PFB6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Load drive shell", "Place the drive-side bearing shell in the press nest", "press nest",
     "1 drive-side shell p11005 (base)", "15", ""),
    ("20", "Press drive bearing", "Press a cartridge bearing into the drive-side shell", "bearing press",
     "1 cartridge bearing p11001", "40", "10"),
    ("30", "Press non-drive bearing", "Press a cartridge bearing into the non-drive shell", "bearing press",
     "1 non-drive shell p11006; 1 cartridge bearing p11001", "40", "10"),
    ("40", "Fit O-rings", "Roll an O-ring into the outer groove of each shell", "O-ring cone",
     "2 O-rings p11007", "30", "20; 30"),
    ("50", "Insert spindle sleeve", "Push the spindle sleeve through both shells", "sleeve mandrel",
     "1 spindle sleeve p11004", "20", "40"),
    ("60", "Snap dust caps", "Snap a dust cap onto each bearing face", "cap pusher",
     "2 dust caps p11008", "25", "50"),
    ("70", "Apply lot label", "Print the lot label and stick it on the drive-side shell", "label printer",
     "1 lot label p11009", "15", "60"),
    ("80", "Drag check", "Turn the bearings on the drag gauge and note the drag torque", "drag gauge",
     "", "35", "70"),
]

PMS2_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After")
PMS2_ROWS = [
    (1, "Load spider", "Set the spider body on the spline fixture, drive side up.", "spline fixture",
     "1 spider body p11010 (base)", 0.5, None),
    (2, "Bond strain gauges", "Bond the strain gauge strip to the spider arms and let it cure.", "gauge bonding jig",
     "1 strain gauge strip p11011", 4, "1"),
    (3, "Mount electronics board", "Screw the electronics board into the spider pocket.", "torque driver",
     "1 electronics board p11012; 3 M2 screws p11013", 2, "1"),
    (4, "Solder gauge leads", "Solder the strain gauge leads to the board pads.", "soldering iron",
     None, 1.5, "2; 3"),
    (5, "Fit battery cover", "Insert the coin cell and twist the battery cover shut.", "cover key",
     "1 coin cell battery p11014; 1 battery cover p11015", 1, "4"),
    (6, "Bolt chainring", "Bolt the chainring to the spider arms.", "torque wrench",
     "1 chainring p11016; 4 chainring bolts p11017", 2, "1"),
    (7, "Zero-offset calibration", "Run the zero-offset calibration on the calibration rig.", "calibration rig",
     None, 3, "5; 6"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Press-fit bottom bracket PFB6 - work instruction", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: bearings must be at room temperature before pressing.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 32, 64, 18, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PFB6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PMS2"
    ws["A1"] = "Power meter spider PMS2"
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(PMS2_HEADER))
    for row in PMS2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 60, 20, 50, 11, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "pfb6-work-instruction.pdf")
    make_xlsx(DOCS / "pms2-routing.xlsx")
