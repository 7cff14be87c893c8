"""Generate the Excel and PDF documents of the blind444 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/omb6-routing.xlsx (openpyxl, one sheet, title rows above a routing table with op codes
10-80, times in seconds) and docs/vmb5-work-instruction.pdf (fpdf2, heading and a ruled step table,
times in minutes). The Markdown table (qpm2) and the numbered text (fpm4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

OMB6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load bell housing", "Place the machined bell housing in the press nest, open side up.", "press nest",
     "1 bell housing p12750 (base)", 12, ""),
    (20, "Bond arc magnets", "Glue the fourteen arc magnets into the bell wall with alternating poles.",
     "magnet placement jig", "14 arc magnets p12751; 1 magnet adhesive p12752", 150, "10"),
    (30, "Cure magnet adhesive", "Put the bell in the oven until the magnet adhesive has set.", "curing oven",
     "", 240, "20"),
    (40, "Press motor shaft", "Press the steel motor shaft into the bell hub.", "arbor press",
     "1 motor shaft p12753", 35, "10"),
    (50, "Fit shaft circlip", "Snap the retaining ring into the shaft groove under the hub.", "circlip pliers",
     "1 retaining ring p12745", 20, "40"),
    (60, "Balance bell", "Spin the bell on the balancing stand and add balance putty at the heavy spot.",
     "balancing stand", "1 balance putty p12754", 90, "30; 50"),
    (70, "Mount prop adapter", "Bolt the prop adapter onto the bell top with four screws.", "torque driver",
     "1 prop adapter p12755; 4 M2 screws p12756", 45, "60"),
    (80, "Final inspection", "Check the magnet gap and the shaft runout.", "dial indicator", "", 60, "70"),
]

VMB5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load bell shell", "Set the vented bell shell in the bell fixture", "bell fixture",
     "1 vented bell shell p12758 (base)", "0.5", ""),
    ("2", "Glue magnets", "Glue the twelve arc magnets into the shell wall", "magnet placement jig",
     "12 arc magnets p12751", "3", "1"),
    ("3", "Press bearing", "Press the ball bearing into the shell hub", "bearing press",
     "1 ball bearing p12759", "1", "1"),
    ("4", "Press shaft", "Press the motor shaft through the bearing", "arbor press",
     "1 motor shaft p12753", "1", "3"),
    ("5", "Cure adhesive", "Cure the magnet glue in the oven", "curing oven", "", "4", "2"),
    ("6", "Balance bell", "Balance the bell on the stand with putty", "balancing stand",
     "1 balance putty p12754", "1.5", "4; 5"),
    ("7", "Runout check", "Measure the runout of the bell rim", "dial indicator", "", "1", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "OMB6"
    ws.append(["Routing sheet: outrunner motor bell OMB6"])
    ws.append(["Stator size 2207. Wear magnet-safe gloves."])
    ws.append([])
    for row in OMB6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: vented motor bell VMB5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 80, 36, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in VMB5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "omb6-routing.xlsx")
    make_pdf(DOCS / "vmb5-work-instruction.pdf")
