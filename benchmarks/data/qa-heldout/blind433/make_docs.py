"""Generate the Excel and PDF documents of the blind433 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bft7-routing.xlsx (openpyxl: title row, note row, step table with op codes 10-80,
Time (s), Predecessors by op code, a Total row) and docs/prm3-work-instruction.pdf (fpdf2: heading
and a ruled step table with an After column, no times).
The Markdown table (pcs4) and the numbered plain text (rrc2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BFT7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Place tray base", "Place the bypass tray base in the tray nest.", "tray nest",
     "1 bypass tray base p12567 (base)", 15, ""),
    (20, "Fit extension flap", "Clip the extension flap into the hinge slots of the base.", "snap-fit press",
     "1 extension flap p12568", 25, "10"),
    (30, "Mount paper guides", "Set both paper guides on the base rails and check they slide freely.",
     "guide setting gauge", "2 paper guides p12569", 40, "10"),
    (40, "Press friction pad", "Press the friction pad into the pocket next to the feed opening.", "snap-fit press",
     "1 friction pad p12566", 20, "30"),
    (50, "Install hinge arms", "Fit both hinge arms between base and flap and drive in the two screws.",
     "torque driver", "2 hinge arms p12570; 2 M3 tapping screws p12565", 55, "20; 40"),
    (60, "Fit paper sensor", "Plug the paper-present sensor into its holder and route the lead.", "ESD tweezers",
     "1 paper sensor p12571", 35, "50"),
    (70, "Adjust guide stops", "Set the guide end stops to A4 width and lock them.", "hex key", "", 30, "50"),
    (80, "Feed test", "Feed ten sheets through the tray and check for skew and double feeds.", "feed test rig",
     "", 60, "60; 70"),
]

PRM3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Set pickup shaft", "Lay the pickup shaft in the V-block of the roller press", "roller press",
     "1 pickup shaft p12572 (base)", ""),
    ("2", "Press one-way clutch", "Press the one-way clutch onto the shaft, flange towards the roller end",
     "roller press", "1 one-way clutch p12573", "1"),
    ("3", "Fit pickup roller", "Slide the pickup roller over the clutch until it clicks in", "roller mandrel",
     "1 pickup roller p12574", "2"),
    ("4", "Mount drive gear", "Push the drive gear onto the other shaft end with the keyway aligned", "gear pusher",
     "1 drive gear p12575", "1"),
    ("5", "Fit e-rings", "Snap an e-ring into each of the two shaft grooves", "e-ring applicator",
     "2 e-rings p12576", "3; 4"),
    ("6", "Spin check", "Turn the gear by hand: the roller must drive one way and free-wheel the other",
     "torque gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: bypass feed tray BFT7"
    ws["A2"] = "Note: handle the paper sensor at the ESD-safe bench only."
    for r, row in enumerate(BFT7_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    total_row = 4 + len(BFT7_ROWS)
    ws.cell(row=total_row, column=2, value="Total")
    ws.cell(row=total_row, column=6, value=sum(row[5] for row in BFT7_ROWS[1:]))
    for col, width in zip("ABCDEFG", (6, 22, 62, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pickup roller module PRM3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 95, 34, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PRM3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bft7-routing.xlsx")
    make_pdf(DOCS / "prm3-work-instruction.pdf")
