"""Generate the Excel and Word documents of the blind453 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/eim5-routing.xlsx (openpyxl: title and note rows, then a step table with op codes
10-80, times in minutes as numbers, `Preceding ops`) and docs/pbi3-assembly.docx (python-docx:
heading, then a step table with a Predecessors column and no times).
The Markdown table (mbv7) and the numbered plain text (sbv9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EIM5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Place housing", "Place the module housing in the housing nest, battery well up.", "housing nest",
     "1 module housing p12908 (base)", 0.25, ""),
    (20, "Insert battery contacts", "Press the two battery contacts into the slots of the battery well.",
     "contact pliers", "2 battery contacts p12910", 0.75, "10"),
    (30, "Mount spark generator board", "Set the spark generator board on the bosses and fix it with two screws.",
     "torque driver", "1 spark generator board p12909; 2 M4 screws p12905", 1.5, "10"),
    (40, "Solder contact wires", "Solder the battery contact wires to the board pads.", "soldering iron", "", 2, "20; 30"),
    (50, "Crimp ignition leads", "Crimp the two ignition leads onto the output terminals of the board.",
     "crimping pliers", "2 ignition leads p12912", 1, "30"),
    (60, "Fit push button", "Push the push button through the front opening onto the board switch.", "button press",
     "1 push button p12911", 0.5, "40"),
    (70, "Spark test", "Fire the module into a 4 mm test gap and check each lead for a steady spark.", "spark tester",
     "", 1, "50; 60"),
    (80, "Screw on battery cap", "Screw the battery cap onto the battery well.", "cap wrench",
     "1 battery cap p12913", 0.25, "70"),
]

PBI3_ROWS = [
    ("Step", "Operation", "Description", "Tools", "Parts", "Predecessors"),
    ("1", "Clamp igniter body", "Clamp the igniter body in the assembly fixture.", "assembly fixture",
     "1 igniter body p12914 (base)", ""),
    ("2", "Insert piezo element", "Drop the piezo element into the body bore, contact end first.", "ESD tweezers",
     "1 piezo element p12915", "1"),
    ("3", "Fit striker spring", "Hook the striker spring onto the hammer behind the piezo element.", "spring hook",
     "1 striker spring p12917", "2"),
    ("4", "Press in electrode", "Press the ceramic-insulated electrode into the nose of the body.", "electrode press",
     "1 igniter electrode p12916", "1"),
    ("5", "Crimp ignition lead", "Crimp the ignition lead onto the electrode terminal.", "crimping pliers",
     "1 ignition lead p12912", "4"),
    ("6", "Snap on push cap", "Press the push cap over the striker spring until it clicks in.", "assembly fixture",
     "1 push cap p12918", "3"),
    ("7", "Spark test", "Press the cap ten times and check for a spark across the electrode gap.", "spark tester",
     "", "5; 6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "EIM5"
    ws["A1"] = "Routing sheet: electronic igniter module EIM5"
    ws["A2"] = "Note: ESD-protected area, wear a wrist strap."
    for r, row in enumerate(EIM5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 28, 60, 18, 44, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Push-button igniter module PBI3 — assembly instruction", level=1)
    table = doc.add_table(rows=0, cols=len(PBI3_ROWS[0]))
    table.style = "Table Grid"
    for row in PBI3_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind453"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "eim5-routing.xlsx")
    make_docx(DOCS / "pbi3-assembly.docx")
