"""Generate the Excel and PDF documents of the blind559 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/vpa37-routing.xlsx (openpyxl: a title row, a blank row, a step table with op codes
10-70 and times in seconds, no predecessor column: steps in document order) and
docs/apa29-work-instruction.pdf (fpdf2: a heading and a ruled step table, times in minutes,
After naming step numbers). The Markdown table (lth58) and the numbered plain text (eth46) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VPA37_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (10, "Load adapter body", "Place the brass adapter body in the adapter nest, thread up.", "adapter nest",
     "1 adapter body p14667 (base)", 15),
    (20, "Press guide bushing", "Press the guide bushing into the bore of the body until it bottoms.", "adapter press",
     "1 guide bushing p14668", 30),
    (30, "Insert transfer pin", "Slide the transfer pin through the guide bushing.", "pin tweezers",
     "1 transfer pin p14669", 20),
    (40, "Fit pin O-rings", "Roll the two O-rings onto the collar of the transfer pin.", "O-ring cone",
     "2 O-rings p14670", 40),
    (50, "Tighten union nut", "Screw the union nut onto the adapter body and tighten it.", "union wrench",
     "1 union nut p14671", 35),
    (60, "Fit locking clip", "Push the locking clip into the groove of the union nut.", "clip pliers",
     "1 locking clip p14666", 25),
    (70, "Stroke check", "Press the transfer pin down and measure its travel.", "stroke gauge", "", 45),
]

APA29_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load angle body", "Place the angle body in the adapter nest, outlet to the left", "adapter nest",
     "1 angle body p14678 (base)", "0.25", ""),
    ("2", "Press guide bushing", "Press the guide bushing into the vertical bore", "adapter press",
     "1 guide bushing p14668", "0.5", "1"),
    ("3", "Set deflection lever", "Set the deflection lever on its pivot in the elbow", "lever jig",
     "1 deflection lever p14679", "1", "1"),
    ("4", "Insert transfer pin", "Slide the transfer pin through the bushing onto the lever", "pin tweezers",
     "1 transfer pin p14669", "0.5", "2; 3"),
    ("5", "Tighten union nut", "Screw the union nut onto the angle body and tighten it", "union wrench",
     "1 union nut p14671", "0.75", "4"),
    ("6", "Stroke check", "Press the pin at the horizontal outlet and measure the travel", "stroke gauge",
     "", "1.5", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: valve pin adapter VPA37"])
    ws.append([])
    for row in VPA37_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEF", (6, 22, 60, 16, 30, 10)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: angle pin adapter APA29", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 84, 30, 56, 20, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in APA29_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "vpa37-routing.xlsx")
    make_pdf(DOCS / "apa29-work-instruction.pdf")
