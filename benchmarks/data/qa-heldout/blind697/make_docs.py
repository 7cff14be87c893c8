"""Generate the Excel and PDF documents of the blind697 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/snt5-routing.xlsx (openpyxl, title rows above a step table, times in seconds) and
docs/tnz2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (hsj3) and the numbered plain-text instruction (hrs7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SNT5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (1, "Load trigger housing", "Place the trigger housing in the housing nest, spout forward.", "housing nest",
     "1 trigger housing p16970 (base)", 15, ""),
    (2, "Insert piston", "Push the piston with its cup seal into the pump cylinder.", "piston press",
     "1 piston p16971; 1 cup seal p16972", 35, "1"),
    (3, "Fit return spring", "Drop the return spring over the piston stem.", "spring tweezers",
     "1 return spring p16973", 20, "2"),
    (4, "Press check valve", "Press the check valve into the inlet port of the housing.", "arbor press",
     "1 check valve p16974", 30, "1"),
    (5, "Mount trigger lever", "Set the trigger lever on the housing lugs and press the pivot pin through.",
     "arbor press", "1 trigger lever p16975; 1 pivot pin p16976", 40, "3; 4"),
    (6, "Screw on nozzle", "Screw the adjustable nozzle onto the spout until it clicks.", "nozzle driver",
     "1 adjustable nozzle p16977", 25, "5"),
    (7, "Attach dip tube", "Push the dip tube onto the inlet spigot under the check valve.", "tube pliers",
     "1 dip tube p16978", 15, "4"),
    (8, "Spray test", "Prime the pump, give ten strokes and check the spray pattern.", "spray test stand",
     "", 60, "6; 7"),
]

TNZ2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load housing", "Place the trigger housing in the housing nest", "housing nest",
     "1 trigger housing p16970 (base)", "0.25", ""),
    ("2", "Press check valve", "Press the check valve into the inlet port", "arbor press",
     "1 check valve p16974", "0.5", "1"),
    ("3", "Fit return spring", "Hook the return spring onto the spring post", "spring tweezers",
     "1 return spring p16973", "0.5", "1"),
    ("4", "Insert pivot pins", "Press both pivot pins through the housing lugs", "arbor press",
     "2 pivot pins p16976", "0.5", "2; 3"),
    ("5", "Clip foam screen", "Clip the foam screen over the spout until it latches", "snap fixture",
     "1 foam screen p16979", "1", "4"),
    ("6", "Foam test", "Spray soapy water and check the foam pattern on the target card", "spray test stand",
     "", "1.5", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "SNT5 routing"
    ws["A1"] = "Routing sheet: spray nozzle trigger SNT5"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(SNT5_ROWS, start=3):
        for c, val in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=val)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 38, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind697"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: foam spray nozzle trigger TNZ2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 84, 32, 62, 20, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TNZ2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "snt5-routing.xlsx")
    make_pdf(DOCS / "tnz2-work-instruction.pdf")
