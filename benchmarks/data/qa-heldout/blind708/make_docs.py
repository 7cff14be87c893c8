"""Generate the Excel document of the blind708 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcb6-routing.xlsx (openpyxl: a title row, then a step table with op codes 10-80,
times in seconds, preceding ops) and docs/tcp4-work-instruction.pdf (fpdf2: a heading and a ruled
step table, times in minutes). The Markdown table (qck5) and the prose text (hcc7) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCB6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place cap shell", "Seat the cap shell in the cap nest, thread up.", "cap nest",
     "1 cap shell p17150 (base)", 15, ""),
    (20, "Press push button", "Press the push button into the centre bore of the shell.", "arbor press",
     "1 push button p17151", 30, "10"),
    (30, "Insert return spring", "Set the return spring under the push button.", "micro tweezers",
     "1 return spring p17152", 20, "20"),
    (40, "Fit O-rings", "Roll the two O-rings into the grooves on the shell.", "O-ring cone",
     "2 O-rings p17153", 45, "10"),
    (50, "Apply thread sealant", "Lay a bead of thread sealant around the cap thread.", "sealant dispenser",
     "1 thread sealant p17154", 25, "40"),
    (60, "Snap retaining clip", "Snap the retaining clip into the shell groove so it holds the button.",
     "snap fixture", "1 retaining clip p17155", 20, "30; 50"),
    (70, "Laser mark lot number", "Laser-mark the lot number on the cap face.", "laser marker", "", 35, "60"),
    (80, "Leak test", "Pressurise the cap on the test mandrel and check for air leaks.", "leak tester", "", 90, "70"),
]

TCP4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp cap body", "Clamp the cap body in the cap nest, bore up", "cap nest",
     "1 cap body p17157 (base)", "0.5", ""),
    ("2", "Fit thread O-ring", "Roll the O-ring into the groove below the thread", "O-ring cone",
     "1 O-ring p17153", "0.75", "1"),
    ("3", "Press bearing seat", "Press the bearing seat insert into the cap bore", "arbor press",
     "1 bearing seat insert p17158", "1", "1"),
    ("4", "Insert wave spring", "Lay the wave spring on the bearing seat", "spring hook",
     "1 wave spring p17159", "0.5", "3"),
    ("5", "Apply thread sealant", "Lay a bead of thread sealant on the first turns of the thread",
     "sealant dispenser", "1 thread sealant p17154", "0.5", "2"),
    ("6", "Leak test", "Screw the cap onto the test head and check for air leaks", "leak tester", "", "1.5", "4; 5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Work instruction: turbine cap TCB6"])
    ws.append(["Push-button turbine cap, rev. A"])
    ws.append([])
    for row in TCB6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind708"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: screw-on turbine cap TCP4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 56, 20, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TCP4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tcb6-routing.xlsx")
    make_pdf(DOCS / "tcp4-work-instruction.pdf")
