"""Generate the Excel and PDF documents of the blind435 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wcd5-routing.xlsx (openpyxl, title row, a note row, a routing table with op codes 10-80,
times in seconds) and docs/dcd6-work-instruction.pdf (fpdf2, heading and a ruled step table, no times).
The Markdown table (smh4) and the numbered plain text (kth7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WCD5_HEADER = ("Op.", "Operation", "Description", "Tool", "Parts", "Std. time (s)", "Preceding ops")
WCD5_ROWS = [
    (10, "Load dock base", "Place the dock base in the dock nest, coil pocket up.", "dock nest",
     "1 dock base p12608 (base)", 15, ""),
    (20, "Place ferrite shield", "Lay the ferrite shield flat in the coil pocket.", "ESD tweezers",
     "1 ferrite shield p12610", 20, "10"),
    (30, "Press charging coil", "Press the charging coil onto the ferrite shield.", "coil press",
     "1 charging coil p12609", 40, "20"),
    (40, "Mount driver board", "Set the driver board on the standoffs and drive in the two screws.", "torque driver",
     "1 driver board p12611; 2 M2 screws p12607", 55, "10"),
    (50, "Solder coil leads", "Solder the two coil leads to the driver board pads.", "soldering iron",
     "", 60, "30; 40"),
    (60, "Insert USB-C socket", "Push the USB-C socket into the rear opening of the base.", "socket press",
     "1 USB-C socket p12612", 25, "40"),
    (70, "Snap top cover", "Snap the top cover onto the dock base all round.", "snap fixture",
     "1 top cover p12613", 30, "50; 60"),
    (80, "Charge test", "Put a test handle on the dock and check the charging current.", "charge tester",
     "", 45, "70"),
]

DCD6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load dock housing", "Place the dock housing upside down in the dock nest", "dock nest",
     "1 dock housing p12617 (base)", ""),
    ("2", "Press charging coils", "Press both charging coils into the two coil pockets", "coil press",
     "2 charging coils p12609", "1"),
    ("3", "Mount driver board", "Set the driver board on its bosses and drive in the two screws", "torque driver",
     "1 driver board p12611; 2 M2 screws p12607", "1"),
    ("4", "Wire coils to board", "Solder the leads of both coils to the driver board", "soldering iron", "", "2; 3"),
    ("5", "Fit light pipe", "Push the LED light pipe into the front window over the status LED", "vacuum pen",
     "1 LED light pipe p12618", "3"),
    ("6", "Snap base plate", "Snap the base plate onto the housing", "snap fixture", "1 base plate p12619", "4; 5"),
    ("7", "Charge test", "Set two test handles on the dock and check both charging currents", "charge tester", "", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: wireless charging dock WCD5"])
    ws.append(["Note: handle the ferrite shield with gloves, it chips easily."])
    ws.append([])
    ws.append(list(WCD5_HEADER))
    for row in WCD5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 16, 42, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: dual charging dock DCD6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 32, 70, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DCD6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wcd5-routing.xlsx")
    make_pdf(DOCS / "dcd6-work-instruction.pdf")
