"""Generate the Excel and PDF documents of the blind699 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lpr2-routing.xlsx (openpyxl, a title row above a routing table with op codes 10-80,
seconds, Preceding ops) and docs/fpr6-routing.pdf (fpdf2, heading and a ruled step table, times in
minutes, After column). The Markdown table (bta5) and the numbered plain-text instruction (cta7, no
times, no predecessors: document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LPR2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load retainer housing", "Place the retainer housing in the nest.", "retainer nest",
     "1 retainer housing p17006 (base)", 20, None),
    (20, "Insert compression spring", "Drop the compression spring into the housing bore.", "spring tweezers",
     "1 compression spring p17007", 15, "10"),
    (30, "Fit plunger", "Push the plunger down onto the spring.", "arbor press", "1 plunger p17008", 30, "20"),
    (40, "Press bushing", "Press the bronze bushing into the housing flange.", "hydraulic press",
     "1 bronze bushing p17009", 45, "10"),
    (50, "Seat retaining ring", "Snap the retaining ring into the groove above the plunger.", "snap ring pliers",
     "1 retaining ring p17010", 20, "30; 40"),
    (60, "Fasten cover", "Put the cover plate on and tighten the four cap screws.", "torque wrench",
     "1 cover plate p17011; 4 M8 cap screws p17012", 55, "50"),
    (70, "Stamp part number", "Stamp the part number into the cover plate.", "stamping punch", None, 25, "60"),
    (80, "Function check", "Push the plunger in by hand and check that it springs back fully.", "push gauge",
     None, 35, "70"),
]

FPR6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load pin shell", "Set the split pin shell in the holding fixture", "holding fixture",
     "1 pin shell p17016 (base)", "0.5", ""),
    ("2", "Press elastomer core", "Press the elastomer core into the pin shell", "hydraulic press",
     "1 elastomer core p17017", "1.5", "1"),
    ("3", "Fit end washers", "Put one end washer on each end of the shell", "washer tongs",
     "2 end washers p17018", "1", "1"),
    ("4", "Snap retaining rings", "Snap a retaining ring over each end washer", "snap ring pliers",
     "2 retaining rings p17010", "1", "2; 3"),
    ("5", "Grease pin", "Brush grease over the outer surface of the pin", "grease brush",
     "1 grease sachet p17019", "0.5", "4"),
    ("6", "Compression test", "Squeeze the pin in the rig and check the spring-back force", "compression tester",
     "", "2", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "LPR2 routing"
    ws.append(["Routing sheet: lock pin retainer LPR2"])
    ws.append([])
    for row in LPR2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: flex pin retainer FPR6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FPR6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lpr2-routing.xlsx")
    make_pdf(DOCS / "fpr6-routing.pdf")
