"""Generate the Excel and PDF documents of the blind566 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wba71-routing.xlsx (openpyxl: title row, note row, step table with op codes 10-70,
`Time (s)` as numbers, `Predecessors`) and docs/fha36-work-instruction.pdf (fpdf2: heading and a
ruled step table with an After column, no times). The Markdown table (wap58) and the numbered
plain text (rph24) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WBA71_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load adapter body", "Place the adapter body in the adapter nest, hook side up.", "adapter nest",
     "1 adapter body p14790 (base)", 15, ""),
    (20, "Press spring pin", "Press the spring pin through the hinge bore of the body.", "pin press",
     "1 spring pin p14789", 25, "10"),
    (30, "Snap locking clip", "Snap the locking clip onto the spring pin until it clicks.", "clip fixture",
     "1 locking clip p14791", 20, "20"),
    (40, "Fit damping pad", "Push the rubber damping pad into the pocket under the hook.", "pad pusher",
     "1 damping pad p14792", 30, "10"),
    (50, "Grease hinge", "Put a drop of grease on the hinge between clip and body.", "grease gun",
     "", 10, "30; 40"),
    (60, "Fit adapter cover", "Click the adapter cover over the locking clip.", "clip fixture",
     "1 adapter cover p14793", 20, "50"),
    (70, "Pull-off test", "Pull on the clip with the test hook and check the release force.", "force gauge",
     "", 40, "60"),
]

FHA36_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load hook shell", "Place the hook adapter shell in the shell fixture", "shell fixture",
     "1 hook adapter shell p14798 (base)", ""),
    ("2", "Press spring pins", "Press the two spring pins through the side walls of the shell", "pin press",
     "2 spring pins p14789", "1"),
    ("3", "Fit end caps", "Push the two end caps onto the open ends of the shell", "cap pusher",
     "2 end caps p14799", "1"),
    ("4", "Snap locking clip", "Snap the locking clip over both spring pins", "clip fixture",
     "1 locking clip p14791", "2"),
    ("5", "Laser mark size code", "Laser-mark the blade size code on the shell", "laser marker", "", "3"),
    ("6", "Release force check", "Pull the clip with the force gauge and check the release force", "force gauge",
     "", "4; 5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "WBA71"
    ws.append(["Routing: wiper blade adapter WBA71"])
    ws.append(["Side-lock adapter for flat blades on 9 x 3 mm hook arms. Times in seconds."])
    ws.append([])
    for row in WBA71_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 36, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: flat blade hook adapter FHA36", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 30, 64, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FHA36_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wba71-routing.xlsx")
    make_pdf(DOCS / "fha36-work-instruction.pdf")
