"""Generate the Excel and PDF documents of the blind496 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rsp29-routing.xlsx (openpyxl, a title row and a step table with op codes 10-70,
times in seconds, preceding ops) and docs/srn52-work-instruction.pdf (fpdf2, heading and a
ruled step table, times in minutes). The Markdown table (wgn47) and the numbered plain-text
instruction (sgn63) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RSP29_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load seal carrier", "Place the seal carrier in the assembly nest, flange down.", "assembly nest",
     "1 seal carrier p13626 (base)", 15, None),
    (20, "Insert step seal", "Push the PTFE step seal and its energiser O-ring into the front groove.",
     "seal installation cone", "1 step seal p13627; 1 energiser O-ring p13628", 50, "10"),
    (30, "Size step seal", "Run the sizing mandrel through to bring the step seal back to size.", "sizing mandrel",
     None, 35, "20"),
    (40, "Insert buffer ring", "Snap the buffer ring into the rear groove.", "O-ring pick",
     "1 buffer ring p13629", 30, "10"),
    (50, "Fit wiper seal", "Press the wiper seal into the front face of the carrier.", "wiper press",
     "1 wiper seal p13622", 40, "40"),
    (60, "Fit retaining clips", "Snap the three retaining clips over the carrier flange.", "clip pliers",
     "3 retaining clips p13630", 45, "30; 50"),
    (70, "Bag and label", "Put the seal pack in a poly bag and stick the kit label on it.", "label printer",
     "1 poly bag p13631; 1 kit label p13632", 20, "60"),
]

SRN52_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp retainer nut", "Clamp the retainer nut in the soft-jaw vise", "soft-jaw vise",
     "1 retainer nut p13637 (base)", "0.5", ""),
    ("2", "Fit face O-ring", "Lay the O-ring into the face groove of the nut", "O-ring pick",
     "1 O-ring p13623", "0.5", "1"),
    ("3", "Press seal retainer", "Press the seal retainer ring into the nut bore", "wiper press",
     "1 seal retainer ring p13638", "1.5", "1"),
    ("4", "Set snap ring", "Set the internal snap ring in its groove behind the retainer", "snap ring pliers",
     "1 internal snap ring p13639", "1", "3"),
    ("5", "Leak test", "Pressurise the nut on the test mandrel and watch for leakage", "leak test rig",
     "", "3", "2; 4"),
    ("6", "Paint torque stripe", "Paint a stripe across the nut face as the passed mark", "paint marker",
     "", "0.5", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Rod seal pack RSP29 — assembly routing"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(RSP29_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 24, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: seal retainer nut SRN52", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SRN52_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rsp29-routing.xlsx")
    make_pdf(DOCS / "srn52-work-instruction.pdf")
