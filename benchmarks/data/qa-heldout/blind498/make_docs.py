"""Generate the Excel and PDF documents of the blind498 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tep7-routing.xlsx (openpyxl, title and note rows above a routing table with op codes 10-80,
times in seconds) and docs/fep2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (prf4) and the numbered plain-text list (mrf3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TEP7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load outer tube", "Clamp the outer aluminium tube in the tube vice", "tube vice",
     "1 outer tube p13648 (base)", 15, ""),
    (20, "Rivet lock collar", "Set the lock collar on the mouth of the outer tube and rivet it", "rivet gun",
     "1 lock collar p13654; 2 blind rivets p13653", 50, "10"),
    (30, "Fit twist-lock cam", "Push the twist-lock cam onto the bottom end of the inner tube", "cam press",
     "1 inner tube p13649; 1 twist-lock cam p13650", 35, "10"),
    (40, "Press threaded tip", "Press the threaded metal tip into the top end of the inner tube", "arbor press",
     "1 threaded tip p13651", 40, "30"),
    (50, "Insert inner tube", "Slide the inner tube, cam first, through the collar into the outer tube", "tube vice",
     "", 20, "20; 40"),
    (60, "Fit end plug", "Tap the rubber end plug into the bottom of the outer tube", "rubber mallet",
     "1 end plug p13652", 15, "50"),
    (70, "Lock pull test", "Extend the pole, twist to lock and pull at the rated load", "pull tester",
     "", 45, "60"),
    (80, "Apply barcode label", "Stick the barcode label on the outer tube below the collar", "label printer",
     "1 barcode label p13647", 10, "70"),
]

FEP2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp pole section", "Clamp the fibreglass pole section in the tube vice", "tube vice",
     "1 fibreglass pole section p13655 (base)", "0.5", ""),
    ("2", "Glue tip adapter", "Coat the adapter shank with epoxy and push it into the top of the pole", "glue dispenser",
     "1 tip adapter p13657; 1 epoxy adhesive p13658", "1.5", "1"),
    ("3", "Rivet tip adapter", "Drive two blind rivets through the pole wall into the adapter", "rivet gun",
     "2 blind rivets p13653", "1", "2"),
    ("4", "Slide on foam grip", "Blow the foam grip sleeve over the lower end up to the grip mark", "air grip gun",
     "1 foam grip p13656", "2", "1"),
    ("5", "Tap in end plug", "Tap the rubber end plug into the bottom of the pole", "rubber mallet",
     "1 end plug p13652", "0.5", "4"),
    ("6", "Flex test", "Load the pole at mid-span and check the deflection against the limit", "flex test rig",
     "", "2", "3; 5"),
    ("7", "Apply barcode label", "Stick the barcode label above the foam grip", "label printer",
     "1 barcode label p13647", "0.5", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Telescopic extension pole TEP7"])
    ws.append(["Pole length 1.2 to 2.4 m, aluminium, twist-lock."])
    ws.append([])
    for row in TEP7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 16, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: fibreglass extension pole FEP2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 84, 30, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FEP2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tep7-routing.xlsx")
    make_pdf(DOCS / "fep2-work-instruction.pdf")
