"""Generate the Word and Excel documents of the blind486 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/syk3-routing.xlsx (openpyxl: a title row, then a step table with times in minutes and a
"Depends on" column) and docs/lsb7-work-instruction.docx (python-docx: a heading, a note paragraph
and a step table with operation codes 10-80, times in seconds and "Preceding ops").
The Markdown table (rpa4) and the prose text (vpi2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SYK3_ROWS = [
    ("Step", "Operation", "Work content", "Equipment", "Parts", "Std. time (min)", "Depends on"),
    (1, "Mount centre body", "Place the centre body on the assembly stand with the drive shaft bore vertical.",
     "assembly stand", "1 centre body p13447 (base)", 0.5, None),
    (2, "Press shaft bearings", "Press the two shaft bearings into the centre body.", "arbor press",
     "2 shaft bearings p13441", 2, "1"),
    (3, "Insert yoke", "Set the scotch yoke onto the drive shaft inside the centre body.", "yoke mounting jig",
     "1 scotch yoke p13448", 1, "2"),
    (4, "Mount cylinder", "Bolt the pneumatic cylinder to the centre body flange with four M5 cap screws.",
     "torque driver", "1 pneumatic cylinder p13449; 4 M5 cap screws p13446", 3, "1"),
    (5, "Couple piston rod", "Connect the piston rod to the yoke pin and secure it with the circlip.",
     "circlip pliers", None, 1.5, "3, 4"),
    (6, "Set travel stops", "Screw in the two travel stop bolts and adjust them to 0 and 90 degrees.", "angle gauge",
     "2 travel stop bolts p13450", 4, "5"),
    (7, "Stroke test", "Cycle the actuator ten times at 5 bar and record the stroke time.", "actuator test bench",
     None, 2.5, "6"),
]

LSB7_ROWS = [
    ("Op.", "Operation", "Description", "Tools", "Parts", "Cycle time/s", "Preceding ops"),
    ("10", "Place enclosure base", "Set the enclosure base in the holding nest.", "holding nest",
     "1 enclosure base p13451 (base)", "20", ""),
    ("20", "Insert switch shaft", "Push the switch shaft through the base bushing from below.", "insertion sleeve",
     "1 switch shaft p13452", "35", "10"),
    ("30", "Mount microswitches", "Screw the two microswitches onto the switch bracket.", "torque driver",
     "2 microswitches p13453; 4 M4 screws p13457", "60", "10"),
    ("40", "Set trip cams", "Slide both trip cams onto the shaft and set them to the open and closed positions.",
     "cam setting key", "2 trip cams p13454", "90", "20, 30"),
    ("50", "Wire terminals", "Connect the switch leads to the terminal block.", "terminal screwdriver", "", "75", "40"),
    ("60", "Fit indicator dome", "Press the indicator dome onto the top of the shaft.", "soft-face mallet",
     "1 indicator dome p13456", "25", "50"),
    ("70", "Attach NAMUR adapter", "Fit the NAMUR coupling adapter to the bottom end of the shaft.", "hex key",
     "1 NAMUR coupling adapter p13455", "30", "60"),
    ("80", "Switch test", "Turn the shaft through 90 degrees and check both switch points with the multimeter.",
     "multimeter", "", "50", "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Scotch yoke actuator SYK3 — assembly routing"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(SYK3_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 70, 22, 44, 16, 12)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind486"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Limit switch box LSB7 — work instruction", level=1)
    doc.add_paragraph("Note: set the cams with the shaft in the closed position.")
    table = doc.add_table(rows=0, cols=len(LSB7_ROWS[0]))
    table.style = "Table Grid"
    for row in LSB7_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind486"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "syk3-routing.xlsx")
    make_docx(DOCS / "lsb7-work-instruction.docx")
