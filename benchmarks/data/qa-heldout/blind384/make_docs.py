"""Generate the Excel and PDF documents of the blind384 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/rvk3-routing.xlsx (openpyxl: title row, note row, blank row, a step table with op
codes 10-80, Time (s), Predecessors by op code) and docs/srv6-work-instruction.pdf (fpdf2:
title line and a ruled step table with step numbers, Time (min), After).
The Markdown table (bjp5) and the prose text (fpp8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RVK3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load valve body", "Place the release valve body in the valve fixture.", "valve fixture",
     "1 release valve body p11750 (base)", 15, None),
    (20, "Fit screw O-ring", "Roll the O-ring into the groove at the tip of the release screw.", "O-ring cone",
     "1 O-ring p11751; 1 release screw p11752", 35, "10"),
    (30, "Grease screw thread", "Apply thread grease to the release screw thread.", "grease brush",
     None, 20, "20"),
    (40, "Insert valve ball", "Drop the valve ball into the seat of the body.", "magnetic pick-up",
     "1 steel ball p11744", 20, "10"),
    (50, "Fit seat spring", "Set the seat spring on top of the valve ball.", "spring tweezers",
     "1 seat spring p11753", 25, "40"),
    (60, "Tighten release screw", "Screw the release screw into the body over the spring and tighten it.",
     "torque wrench", None, 45, "30, 50"),
    (70, "Fit handle adapter", "Push the handle adapter onto the screw head and drive in the roll pin.",
     "pin punch", "1 handle adapter p11754; 1 roll pin p11755", 40, "60"),
    (80, "Function test", "Open and close the valve on the leak test rig and check the release flow.",
     "leak test rig", None, 60, "70"),
]

SRV6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp valve body", "Clamp the overload valve body in the valve fixture", "valve fixture",
     "1 overload valve body p11747 (base)", "0.5", ""),
    ("2", "Insert poppet", "Slide the poppet into the body bore, cone end first", "poppet guide",
     "1 poppet p11748", "1", "1"),
    ("3", "Fit seat spring", "Place the seat spring on the poppet", "spring tweezers",
     "1 seat spring p11753", "0.5", "2"),
    ("4", "Fit adjusting screw O-ring", "Roll the O-ring into the groove of the adjusting screw", "O-ring cone",
     "1 O-ring p11751; 1 adjusting screw p11749", "1", "1"),
    ("5", "Tighten adjusting screw", "Screw the adjusting screw into the body over the spring", "torque wrench",
     "", "1.5", "3; 4"),
    ("6", "Set opening pressure", "Turn the adjusting screw on the leak test rig until the valve opens at the rated pressure",
     "leak test rig", "", "2", "5"),
    ("7", "Apply locking lacquer", "Dab locking lacquer over the adjusting screw head", "lacquer pen",
     "", "0.5", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: jack release valve RVK3"])
    ws.append(["Note: check the fixture for chips before each batch."])
    ws.append([])
    for row in RVK3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: overload relief valve SRV6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 82, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SRV6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rvk3-routing.xlsx")
    make_pdf(DOCS / "srv6-work-instruction.pdf")
