"""Generate the Excel and PDF documents of the blind693 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/arr7-routing.xlsx (openpyxl, a title row and an op-code routing table, times in seconds) and
docs/abr5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (npc4) and the numbered plain-text instruction (npg2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ARR7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load ring body", "Put the retaining ring body in the ring nest, knurl down.", "ring nest",
     "1 retaining ring body p16906 (base)", 15, ""),
    (20, "Insert seal washer", "Lay the seal washer on the inner shoulder of the ring.", "O-ring pick",
     "1 seal washer p16907", 20, "10"),
    (30, "Fit thread O-ring", "Roll the Viton O-ring into the relief groove behind the thread.", "O-ring pick",
     "1 Viton O-ring p16903", 25, "20"),
    (40, "Press detent balls", "Press the two detent springs and then the two detent balls into the side bores.",
     "seal press", "2 detent balls p16908; 2 detent springs p16909", 40, "10"),
    (50, "Snap retaining clip", "Snap the retaining clip into the ring so that the air cap cannot fall out.",
     "clip pliers", "1 retaining clip p16910", 30, "30; 40"),
    (60, "Pull on grip sleeve", "Pull the rubber grip sleeve over the knurl with the sleeve mandrel.",
     "sleeve mandrel", "1 grip sleeve p16911", 35, "50"),
    (70, "Thread gauge check", "Screw the ring onto the go/no-go thread gauge by hand.", "thread gauge", "", 45, "60"),
    (80, "Laser mark", "Mark the size code on the front face of the ring.", "laser marker", "", 20, "70"),
]

ABR5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Place baffle ring", "Set the baffle ring body in the holding fixture, front face up", "holding fixture",
     "1 baffle ring body p16917 (base)", "0.5", ""),
    ("2", "Press diffuser insert", "Press the diffuser insert into the centre bore until flush", "seal press",
     "1 diffuser insert p16918", "1", "1"),
    ("3", "Fit O-rings", "Roll the two Viton O-rings onto the outer grooves", "O-ring pick",
     "2 Viton O-rings p16903", "1.5", "1"),
    ("4", "Lay seal washer", "Lay the seal washer on the front face over the diffuser", "spring tweezers",
     "1 seal washer p16907", "0.5", "2"),
    ("5", "Drive locating pin", "Tap the locating pin into its hole in the rim", "pin punch",
     "1 locating pin p16919", "1", "3"),
    ("6", "Flow test", "Blow air through the ring on the flow bench and read the flow rate", "air flow bench",
     "", "2", "4; 5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "ARR7"
    ws.append(["Routing sheet: air cap retaining ring ARR7"])
    ws.append([])
    for row in ARR7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: air cap baffle ring ABR5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in ABR5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "arr7-routing.xlsx")
    make_pdf(DOCS / "abr5-work-instruction.pdf")
