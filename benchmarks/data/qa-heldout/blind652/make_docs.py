"""Generate the PDF and Excel documents of the blind652 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rlh3-work-instruction.pdf (fpdf2, title and a ruled step table, times in minutes)
and docs/hsl4-routing.xlsx (openpyxl, one sheet, title rows above an op-code step table, no times).
The Markdown table (rlv7) and the prose text (hgs9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RLH3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp handle base", "Clamp the handle base in the handle fixture", "handle fixture",
     "1 handle base p16227 (base)", "0.5", ""),
    ("2", "Press pivot bushings", "Press the two pivot bushings into the hinge lugs", "arbor press",
     "2 pivot bushings p16221", "1", "1"),
    ("3", "Insert release rod", "Slide the release rod through the rod guide of the base", "rod guide",
     "1 release rod p16228", "0.75", "1"),
    ("4", "Fit return spring", "Hook the return spring between the base and the hinge lug", "spring hook",
     "1 return spring p16222", "0.5", "2"),
    ("5", "Snap handle cover", "Snap the handle cover over the base and the release rod", "snap fixture",
     "1 handle cover p16229", "1", "3; 4"),
    ("6", "Pull force check", "Pull the handle to the stop and read the force", "force gauge", "", "2", "5"),
]

HSL4_TITLE = "Routing sheet: headrest locking sleeve HSL4"
HSL4_NOTE = "Note: no standard times yet for this sleeve."
HSL4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Predecessors"),
    (10, "Load sleeve body", "Put the sleeve body in the sleeve nest, lock window facing out", "sleeve nest",
     "1 sleeve body p16230 (base)", ""),
    (20, "Insert lock plunger", "Insert the lock plunger through the lock window", "plunger press",
     "1 lock plunger p16231", "10"),
    (30, "Fit plunger spring", "Hook the plunger spring behind the plunger", "spring hook",
     "1 plunger spring p16232", "20"),
    (40, "Snap push button", "Snap the push button onto the plunger head", "snap fixture",
     "1 push button p16233", "30"),
    (50, "Fit retaining clips", "Clip both retaining clips into the side slots of the body", "clip pliers",
     "2 retaining clips p16234", "10"),
    (60, "Gauge check", "Pass the sleeve gauge through the bore and check the lock engages", "sleeve gauge",
     "", "40; 50"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: recliner handle RLH3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 86, 30, 56, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in RLH3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "HSL4"
    ws.append([HSL4_TITLE])
    ws.append([HSL4_NOTE])
    ws.append([])
    for row in HSL4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "rlh3-work-instruction.pdf")
    make_xlsx(DOCS / "hsl4-routing.xlsx")
