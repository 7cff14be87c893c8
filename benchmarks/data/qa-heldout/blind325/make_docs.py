"""Generate the Excel and PDF documents of the blind325 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crc6-routing.xlsx (openpyxl, title rows and one step table, times in minutes) and
docs/tgr2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in seconds).
The Markdown table (sgr4) and the numbered plain-text instruction (grm9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRC6_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Time (min)", "Predecessors"),
    (1, "Fix housing", "Clamp the carriage housing in the carriage jig, open side up", "carriage jig",
     "1 carriage housing p10767 (base)", 0.5, ""),
    (2, "Press roller bearings", "Press two ball bearings into each nylon roller", "arbor press",
     "4 nylon rollers p10768; 8 ball bearings 6204-2RS p10761", 3, "1"),
    (3, "Mount rollers", "Set the four rollers into the housing and push a roller axle through each", "carriage jig",
     "4 roller axles p10769", 2, "2"),
    (4, "Stake axles", "Stake both ends of every roller axle so it cannot walk out", "staking punch",
     "", 1.5, "3"),
    (5, "Fit pivot pin", "Press the pivot pin through the centre bore of the housing", "arbor press",
     "1 pivot pin p10770", 1, "1"),
    (6, "Mount base plate", "Put the mounting plate on the pivot pin and run the two lock nuts on", "torque wrench",
     "1 mounting plate p10771; 2 M16 lock nuts p10765", 2.5, "5"),
    (7, "Fit end covers", "Tap the two dust covers onto the housing ends", "rubber mallet",
     "2 dust covers p10772", 1, "4; 6"),
    (8, "Roll test", "Roll the carriage along a test rail section and check that all four rollers turn", "test rail",
     "", 2, "7"),
]

TGR2_ROWS = [
    ("No.", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    ("1", "Clamp bracket", "Clamp the guide bracket in the bench vice, arms up", "bench vice",
     "1 guide bracket p10778 (base)", "15", ""),
    ("2", "Press roller bearings", "Press one ball bearing into each nylon guide roller", "arbor press",
     "2 nylon guide rollers p10779; 2 ball bearings 6204-2RS p10761", "50", "1"),
    ("3", "Ream axle holes", "Ream the two axle holes in the bracket arms to size", "hand reamer",
     "", "40", "1"),
    ("4", "Mount guide rollers", "Hold the rollers between the arms and push a roller axle through each", "bench vice",
     "2 roller axles p10769", "35", "2; 3"),
    ("5", "Stake axle ends", "Stake the axle ends over on the outside of the arms", "staking punch",
     "", "30", "4"),
    ("6", "Fit fixing bolts", "Put the two bolts through the base slots and tighten the flange nuts", "torque wrench",
     "2 M8 hex bolts p10776; 2 M8 flange nuts p10777", "25", "5"),
    ("7", "Check roller gap", "Measure the gap between the rollers at the narrowest point", "feeler gauge",
     "", "20", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Cantilever roller carriage CRC6"])
    ws.append(["Four-wheel carriage for cantilever sliding gates, galvanised housing"])
    ws.append([])
    for row in CRC6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 48, 11, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: top guide roller bracket TGR2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 80, 28, 70, 16, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TGR2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "crc6-routing.xlsx")
    make_pdf(DOCS / "tgr2-work-instruction.pdf")
