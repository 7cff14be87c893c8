"""Generate the Excel and PDF documents of the blind100 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/miv2-routing.xlsx (openpyxl: a title row, one step table with op codes 10-90,
times in seconds, a Preceding ops column) and docs/scc6-work-instruction.pdf (fpdf2: a heading and a ruled step table with step numbers and an After column, no times).
The Markdown table (btc8) and the numbered plain-text instruction (pwo4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MIV2_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
MIV2_ROWS = [
    (10, "Load enclosure", "Place the aluminium enclosure in the potting nest, open side up.", "potting nest",
     "1 aluminium enclosure p8720 (base)", 15, None),
    (20, "Apply thermal pad", "Lay the thermal pad on the enclosure floor over the MOSFET area.", "pad applicator",
     "1 thermal pad p8721", 30, 10),
    (30, "Mount power board", "Set the power board on the standoffs and screw it down.", "torque driver",
     "1 power board p8722; 4 M3 board screws p8723", 75, 20),
    (40, "Fit DC input leads", "Push the two DC input leads through the cable glands and tighten the glands.",
     "gland spanner", "2 DC input leads p8724; 2 cable glands p8725", 60, 10),
    (50, "Solder terminals", "Solder the DC input leads and the AC trunk cable to the power board pads.",
     "soldering station", "1 AC trunk cable p8726", 90, "30; 40"),
    (60, "Dress cables", "Bundle the leads inside the enclosure with cable ties.", "tie gun",
     "3 cable ties p8727", 25, 50),
    (70, "Pot electronics", "Fill the enclosure with silicone potting compound up to the fill line.",
     "potting dispenser", "1 potting compound p8728", 120, 60),
    (80, "Close lid", "Place the enclosure lid and drive in the lid screws.", "torque driver",
     "1 enclosure lid p8729; 6 M4 screws p8730", 45, 70),
    (90, "Burn-in test", "Run the unit at full load on the burn-in rack and log the output power.", "burn-in rack",
     "", 240, 80),
]

SCC6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Mount heatsink", "Bolt the heatsink to the rear chassis", "torque wrench",
     "1 rear chassis p8740 (base); 1 heatsink p8741", ""),
    ("2", "Fit control board", "Clip the control board onto the chassis rails", "ESD tweezers",
     "1 control board p8742", "1"),
    ("3", "Insert fuse holder", "Press the battery fuse holder into the chassis slot", "insertion press",
     "1 fuse holder p8743", "2"),
    ("4", "Fit battery fuse", "Push the 30 A blade fuse into the fuse holder", "fuse puller",
     "1 30 A blade fuse p8744", "3"),
    ("5", "Connect display", "Plug the LCD display ribbon into the control board", "ESD tweezers",
     "1 LCD display p8746; 1 ribbon cable p8745", "2"),
    ("6", "Screw terminal block", "Fit the terminal block and fasten it with two screws and spring washers",
     "torque driver", "1 terminal block p8747; 2 M4 screws p8730; 2 spring washers p8708", "4; 5"),
    ("7", "Snap front cover", "Snap the front cover onto the chassis", "cover press",
     "1 front cover p8748", "6"),
    ("8", "Charge test", "Connect the PV simulator and a test battery and check the charging current",
     "PV simulator", "", "7"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "MIV2 routing"
    ws.append(["Routing sheet: microinverter MIV2"])
    ws.append(["Line 3, potting area. Operator wears nitrile gloves."])
    ws.append([])
    ws.append(list(MIV2_HEADER))
    for row in MIV2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: solar charge controller SCC6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 34, 80, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SCC6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "miv2-routing.xlsx")
    make_pdf(DOCS / "scc6-work-instruction.pdf")
