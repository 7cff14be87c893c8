"""Generate the Excel and PDF documents of the blind602 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/drl14-routing.xlsx (openpyxl: title and note rows above the step table, op codes
10-80, numeric seconds, Preceding ops) and docs/rlc9-work-instruction.pdf (fpdf2: heading and a
ruled step table with an After column and no time column). The Markdown table (soh27) and the
numbered plain-text instruction (bch36) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DRL14_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
DRL14_ROWS = [
    (10, "Load lock housing", "Place the lock housing in the housing nest, latch side up.", "housing nest",
     "1 lock housing p15388 (base)", 15, ""),
    (20, "Insert release lever", "Push the release lever into the housing slot.", "lever pliers",
     "1 release lever p15389", 25, "10"),
    (30, "Fit locking spring", "Set the locking spring behind the latch nose.", "spring hook",
     "1 locking spring p15390", 20, "10"),
    (40, "Press latch pin", "Press the latch pin through the housing and the release lever.", "pin press",
     "1 latch pin p15391", 30, "20"),
    (50, "Snap latch cover", "Snap the latch cover over the lever and the spring until it clicks.", "snap fixture",
     "1 latch cover p15392", 20, "30; 40"),
    (60, "Grease latch nose", "Apply a thin film of slide grease to the latch nose.", "grease dispenser",
     "1 slide grease p15382", 10, "50"),
    (70, "Screw in adjustment wheel", "Fit the height adjustment wheel and drive in its adjustment screw.",
     "torque screwdriver", "1 adjustment wheel p15393; 1 adjustment screw p15387", 35, "50"),
    (80, "Function test", "Lock the unit onto the test runner and release it ten times.", "runner test rig",
     "", 45, "60; 70"),
]

RLC9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load clip body", "Lay the clip body in the clip nest", "clip nest", "1 clip body p15398 (base)", ""),
    ("2", "Insert locking spring", "Drop the locking spring into the spring pocket", "spring hook",
     "1 locking spring p15390", "1"),
    ("3", "Fit release lever", "Slide the release lever into the clip body guide", "lever pliers",
     "1 release lever p15389", "1"),
    ("4", "Press latch pin", "Press the latch pin through the clip body and the lever", "pin press",
     "1 latch pin p15391", "2; 3"),
    ("5", "Set side adjustment cam", "Turn the side adjustment cam into its seat to the middle position",
     "torque screwdriver", "1 side adjustment cam p15399", "4"),
    ("6", "Gauge check", "Check the latch opening and the free release of the lever with the gauge",
     "go/no-go gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Drawer runner lock DRL14 — assembly routing"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: check the lever spring force on the first part of every shift."
    ws.append([])
    ws.append(list(DRL14_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in DRL14_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 62, 20, 50, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind602"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: runner locking clip RLC9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 92, 34, 62, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in RLC9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "drl14-routing.xlsx")
    make_pdf(DOCS / "rlc9-work-instruction.pdf")
