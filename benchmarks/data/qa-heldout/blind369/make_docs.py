"""Generate the Excel and PDF documents of the blind369 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scd9-routing.xlsx (openpyxl: a title row above the header, op codes 10-80, numeric
seconds, a Preceding ops column) and docs/sca4-work-instruction.pdf (fpdf2: heading and a ruled
step table, step numbers, an After column, no times). The Markdown table (swr3) and the prose
text (bgr6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCD9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load damper housing", "Place the damper housing in the damper nest, track side up.", "damper nest",
     "1 damper housing p11506 (base)", 12, None),
    (20, "Fill damper cylinder", "Dose silicone damping oil into the damper cylinder up to the fill mark.",
     "oil dispenser", "1 damper cylinder p11507", 20, "10"),
    (30, "Insert piston rod", "Push the piston rod into the cylinder and press the rod seal into its mouth.",
     "rod press", "1 piston rod p11508; 1 rod seal p11509", 25, "20"),
    (40, "Hook tension spring", "Hook the tension spring onto the post inside the housing.", "spring hook",
     "1 tension spring p11510", 15, "10"),
    (50, "Fit catch slider", "Slide the catch slider into the housing track and hook the free spring end into it.",
     "slider jig", "1 catch slider p11511", 20, "40"),
    (60, "Mount damper", "Press the filled damper into the housing cradle until it snaps in.", "snap fixture",
     None, 18, "30; 50"),
    (70, "Screw cover plate", "Fit the cover plate and drive in the two countersunk screws.", "torque driver",
     "1 cover plate p11512; 2 countersunk screws p11513", 30, "60"),
    (80, "Cycle test", "Cycle the damper 20 times on the tester and check the closing time.", "damper tester",
     None, 45, "70"),
]

SCA4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp activator bracket", "Clamp the activator bracket in the bracket fixture", "bracket fixture",
     "1 activator bracket p11517 (base)", ""),
    ("2", "Press activator pin", "Press the activator pin into the bracket bore", "pin press",
     "1 activator pin p11518", "1"),
    ("3", "Fit rubber buffer", "Push the rubber buffer over the head of the pin", "buffer pliers",
     "1 rubber buffer p11519", "2"),
    ("4", "Hook return spring", "Hook the tension spring between the bracket lug and the pin lever", "spring hook",
     "1 tension spring p11510", "1"),
    ("5", "Set mounting screws", "Start the two countersunk screws in the mounting holes of the bracket",
     "torque driver", "2 countersunk screws p11513", "3; 4"),
    ("6", "Trigger check", "Push the activator against the trigger gauge and check that it releases",
     "trigger gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "SCD9"
    ws["A1"] = "Soft-close damper SCD9 — assembly routing"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(SCD9_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind369"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: soft-close activator SCA4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 92, 32, 60, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SCA4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scd9-routing.xlsx")
    make_pdf(DOCS / "sca4-work-instruction.pdf")
