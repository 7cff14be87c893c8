"""Generate the Excel and PDF documents of the blind204 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pte8-routing.xlsx (openpyxl: a title line above a step table, op codes 10-70, times in
seconds, branch after op 10 and join at op 50) and docs/trg9-work-instruction.pdf (fpdf2: a heading
and a ruled step table, times in minutes, a straight chain given by an After column).
The Markdown table (spk3) and the numbered plain-text instruction (vxh5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PTE8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Seat ejector housing", "Put the ejector housing in the assembly fixture.", "assembly fixture",
     "1 ejector housing p7750 (base)", 20, None),
    (20, "Insert ejector rod", "Push the ejector rod through the housing bore.", "rod inserter",
     "1 ejector rod p7751", 25, "10"),
    (30, "Fit return spring", "Hook the return spring onto the rod and the housing lug.", "spring hook",
     "1 return spring p7752", 30, "20"),
    (40, "Press ejector collar", "Press the ejector collar onto the lower housing end.", "arbor press",
     "1 ejector collar p7753", 35, "10"),
    (50, "Mount push button", "Snap the push button onto the top of the rod.", "snap fixture",
     "1 push button p7754", 15, "30; 40"),
    (60, "Screw cover plate", "Close the housing with the cover plate and two screws.", "torque screwdriver",
     "1 cover plate p7755; 2 M3 screws p7743", 40, "50"),
    (70, "Ejection force test", "Eject a tip ten times and record the peak force.", "force gauge",
     None, 45, "60"),
]

TRG9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount gripper base", "Clamp the gripper base in the gripper fixture", "gripper fixture",
     "1 gripper base p7770 (base)", "0.5", ""),
    ("2", "Insert jaw guide", "Press the jaw guide into the base slot", "guide press",
     "1 jaw guide p7771", "1", "1"),
    ("3", "Fit gripper jaws", "Set both jaws in the guide and hook the clamp springs behind them",
     "jaw assembly jig", "2 gripper jaws p7772; 2 clamp springs p7745", "1.5", "2"),
    ("4", "Mount micro servo", "Fix the micro servo to the base with two screws", "torque screwdriver",
     "1 micro servo p7774; 2 M3 screws p7743", "2", "3"),
    ("5", "Grip test", "Grip a tube rack and measure the holding force", "force gauge", "", "1", "4"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PTE8"
    ws.append(["Pipette tip ejector PTE8"])
    ws.append(["Manual pipette, single channel. Line 3."])
    ws.append([])
    for row in PTE8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: tube rack gripper TRG9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TRG9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pte8-routing.xlsx")
    make_pdf(DOCS / "trg9-work-instruction.pdf")
