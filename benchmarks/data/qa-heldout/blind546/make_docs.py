"""Generate the Excel and Word documents of the blind546 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/irv4-routing.xlsx (openpyxl, one sheet, a title line, a routing table with op codes
10-80, times in seconds, preceding ops) and docs/bsg7-work-instruction.docx (python-docx, heading,
a note and a step table, times in minutes). The Markdown table (sbv2) and the numbered plain-text
instruction (rpi5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IRV4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load valve body", "Load the die-cast valve body into the valve fixture.", "valve fixture",
     "1 die-cast valve body p14446 (base)", 18, ""),
    (20, "Fit inlet O-rings", "Roll the two inlet O-rings into the grooves of the inlet spigot.", "O-ring tool",
     "2 inlet O-rings p14447", 30, "10"),
    (30, "Insert needle spindle", "Screw the needle spindle into the body until it seats.", "spindle driver",
     "1 needle spindle p14448", 45, "10"),
    (40, "Press safety magnet", "Press the flame-failure safety magnet unit into the rear bore.", "magnet press",
     "1 safety magnet unit p14450", 50, "10"),
    (50, "Screw bonnet", "Set the bonnet over the spindle and drive in the two M4 screws.", "torque driver",
     "1 bonnet p14444; 2 M4 screws p14449", 40, "20; 30"),
    (60, "Connect thermocouple", "Plug the thermocouple into the magnet unit and tighten its nut.",
     "open-end spanner", "1 thermocouple p14452", 35, "40; 50"),
    (70, "Fit control knob", "Press the control knob onto the spindle.", "knob press",
     "1 control knob p14445", 12, "60"),
    (80, "Leak test", "Test the valve at 50 mbar with the magnet held open.", "leak tester", "", 100, "70"),
]

BSG7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load module housing", "Put the module housing in the module nest, battery bay up.", "module nest",
     "1 module housing p14451 (base)", "0.5", ""),
    ("2", "Screw circuit board", "Lay the spark circuit board on the pillars and fix it with the two M4 screws.",
     "torque driver", "1 spark circuit board p14457; 2 M4 screws p14449", "1.5", "1"),
    ("3", "Press battery contacts", "Press the two battery contact springs into the battery bay.",
     "contact press", "2 battery contact springs p14459", "1", "1"),
    ("4", "Crimp electrode lead", "Crimp the electrode lead onto the output tab of the board.", "crimp pliers",
     "1 electrode lead p14455", "1", "2"),
    ("5", "Solder contact wires", "Solder the wires of the contact springs to the board pads.", "soldering iron",
     "", "2", "2; 3"),
    ("6", "Snap housing lid", "Snap the housing lid over the board with the button through its opening.",
     "snap fixture", "1 housing lid p14442", "0.5", "4; 5"),
    ("7", "Spark test", "Insert a test AA cell, press the button and check the spark across a 4 mm gap.",
     "spark gap gauge", "", "1", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "IRV4 routing"
    ws.append(["Routing sheet: infrared burner valve IRV4"])
    ws.append([])
    for row in IRV4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Battery spark generator BSG7 — work instruction", level=1)
    doc.add_paragraph("Note: ESD wrist strap required at the soldering station.")
    table = doc.add_table(rows=0, cols=len(BSG7_ROWS[0]))
    table.style = "Table Grid"
    for row in BSG7_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind546"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "irv4-routing.xlsx")
    make_docx(DOCS / "bsg7-work-instruction.docx")
