"""Generate the Excel and PDF documents of the blind502 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ttc71-routing.xlsx (openpyxl, a title row, a product-family row and a step table with
op codes 10-80, times in seconds, a Preceding ops column) and docs/tmc44-work-instruction.pdf
(fpdf2, heading and a ruled step table without predecessors, so document order; times in seconds
and minutes mixed). The Markdown table (mwl52) and the numbered text (mdh38) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TTC71_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load coupler hub", "Place the coupler hub in the coupler nest, lugs up.", "coupler nest",
     "1 coupler hub p13730 (base)", 20, ""),
    (20, "Press drive insert", "Press the metal drive insert into the hub bore.", "arbor press",
     "1 drive insert p13731", 45, "10"),
    (30, "Insert rubber damper", "Work the rubber damper into the ring groove of the hub.", "assembly pliers",
     "1 rubber damper p13732", 30, "10"),
    (40, "Fit D-shaft bushing", "Press the D-shaft bushing into the drive insert.", "arbor press",
     "1 D-shaft bushing p13733", 40, "20"),
    (50, "Snap retaining clip", "Snap the retaining clip over the damper and the bushing collar.", "clip applicator",
     "1 retaining clip p13734", 25, "30; 40"),
    (60, "Grease drive lugs", "Put a bead of silicone grease on each of the three drive lugs.", "grease dispenser",
     "", 15, "50"),
    (70, "Fasten cover plate", "Lay the cover plate on the hub and drive in the two screws.", "torque screwdriver",
     "1 cover plate p13736; 2 self-tapping screws p13726", 35, "60"),
    (80, "Runout check", "Spin the coupler on the mandrel and read the axial runout.", "dial gauge",
     "", 60, "70"),
]

TMC44_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time"),
    ("1", "Place motor adapter", "Set the motor adapter on the adapter fixture", "adapter fixture",
     "1 motor adapter p13738 (base)", "30 s"),
    ("2", "Press drive insert", "Press the drive insert into the adapter socket", "arbor press",
     "1 drive insert p13731", "40 s"),
    ("3", "Seat coupling spider", "Push the elastomer coupling spider over the insert jaws", "assembly pliers",
     "1 coupling spider p13739", "25 s"),
    ("4", "Tighten set screws", "Turn in both set screws against the motor shaft flat", "hex key",
     "2 set screws p13735", "1 min"),
    ("5", "Apply grease", "Grease the spider jaws lightly", "grease dispenser", "", "20 s"),
    ("6", "Spin test", "Run the coupler on the test motor and listen for knocking", "test motor stand", "",
     "1.5 min"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TTC71"
    ws.append(["Routing sheet: turntable coupler TTC71"])
    ws.append(["Product family: turntable couplers"])
    ws.append([])
    for row in TTC71_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 48, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: turntable motor coupler TMC44", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 90, 36, 60, 18), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TMC44_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ttc71-routing.xlsx")
    make_pdf(DOCS / "tmc44-work-instruction.pdf")
