"""Generate the Excel and PDF documents of the blind340 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wf8-routing.xlsx (openpyxl, a title line above a step table, op codes 10-80, times in
seconds as numbers, `Preceding ops`) and docs/tnc6-work-instruction.pdf (fpdf2, heading, a note line
and a ruled step table, no times). The Markdown table (zf4) and the numbered plain text (nc3) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WF8_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
WF8_ROWS = [
    (10, "Load foot body", "Place the walking foot body in the nest, shank upwards.", "foot nest",
     "1 walking foot body p11029 (base)", 15, ""),
    (20, "Press pivot pin", "Press the pivot pin through both lugs of the body.", "pin press",
     "1 pivot pin p11030", 30, "10"),
    (30, "Mount upper feed plate", "Set the toothed upper feed plate on the pivot pin.", "assembly tweezers",
     "1 upper feed plate p11031", 40, "20"),
    (40, "Hook return spring", "Hook the return spring between the feed plate and the body.", "spring hook",
     "1 return spring p11032", 25, "30"),
    (50, "Screw operating fork", "Fix the operating fork to the side of the body with two screws.", "torque driver",
     "1 operating fork p11033; 2 M2.5 screws p11021", 35, "10"),
    (60, "Snap lower sole", "Snap the lower sole onto the body below the feed plate.", "snap fixture",
     "1 lower sole p11034", 20, "40; 50"),
    (70, "Oil pivot", "Put one drop of oil on each end of the pivot pin.", "oil dispenser", "", 10, "60"),
    (80, "Walking check", "Rock the operating fork and check that the upper plate moves with the feed.",
     "stroke tester", "", 45, "70"),
]

TNC6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Seat clamp block", "Put the twin needle clamp block in the holding fixture", "holding fixture",
     "1 twin clamp block p11038 (base)", ""),
    ("2", "Press needle bushes", "Press a needle guide bush into each of the two bores", "bush press",
     "2 needle guide bushes p11036", "1"),
    ("3", "Insert spacer plate", "Slide the spacer plate into the slot between the two bores", "assembly tweezers",
     "1 spacer plate p11039", "1"),
    ("4", "Turn in thumb screws", "Turn a thumb screw into each side hole until it reaches the bore",
     "flat screwdriver", "2 thumb screws p11020", "2; 3"),
    ("5", "Clip thread guides", "Clip a thread guide onto each side of the block", "guide pliers",
     "2 thread guides p11037", "4"),
    ("6", "Needle spacing check", "Insert two test needles and check their spacing and height", "needle gauge",
     "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet — walking foot WF8"])
    ws.append([])
    ws.append(list(WF8_HEADER))
    for row in WF8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 62, 18, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: twin needle clamp TNC6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: use 2.0 mm twin test needles only.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 42, 92, 34, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TNC6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wf8-routing.xlsx")
    make_pdf(DOCS / "tnc6-work-instruction.pdf")
