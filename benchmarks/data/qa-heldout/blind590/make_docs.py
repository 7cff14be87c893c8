"""Generate the Excel and PDF documents of the blind590 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/csr3-routing.xlsx (openpyxl, a title row and a step table with op codes, times in
seconds) and docs/bpc5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in
minutes). The Markdown table (blx4) and the prose text (bds2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CSR3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load cyclone cone", "Place the cyclone cone in the cone nest.", "cone nest",
     "1 cyclone cone p15190 (base)", 15, ""),
    (20, "Press lip seal", "Press the lip seal onto the cone rim until it sits flush.", "seal press",
     "1 lip seal p15191", 35, "10"),
    (30, "Grease seal lip", "Brush a thin film of grease on the seal lip.", "grease brush",
     "1 seal grease p15192", 20, "20"),
    (40, "Insert mesh filter", "Push the mesh filter into the cone shroud.", "shroud jig",
     "1 mesh filter p15193", 30, "10"),
    (50, "Fit shroud ring", "Twist the shroud ring onto the cone until it clicks.", "shroud jig",
     "1 shroud ring p15194", 25, "30; 40"),
    (60, "Screw dust cap", "Fit the dust cap and drive in the four screws.", "torque driver",
     "1 dust cap p15195; 4 M2 screws p15185", 50, "50"),
    (70, "Leak test", "Pressurise the cyclone and check the seal for leaks.", "leak tester",
     "", 90, "60"),
]

BPC5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp top shell", "Clamp the battery pack top shell in the pack fixture", "pack fixture",
     "1 pack top shell p15186 (base)", "0.5", ""),
    ("2", "Press pack gasket", "Press the rubber gasket into the shell groove", "seal press",
     "1 pack gasket p15188", "1", "1"),
    ("3", "Insert catch slider", "Slide the catch slider into the shell guide rails", "slider jig",
     "1 catch slider p15187", "1", "1"),
    ("4", "Hook latch springs", "Hook both latch springs behind the catch slider", "spring hook",
     "2 latch springs p15182", "1.5", "3"),
    ("5", "Screw catch cover", "Fit the catch cover and drive in the three screws", "torque driver",
     "1 catch cover p15189; 3 M2 screws p15185", "2", "2; 4"),
    ("6", "Release force test", "Dock the pack, press the catch and log the release force", "force gauge",
     "", "1", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: cyclone seal ring CSR3"])
    ws.append(["Cyclone stage of a cordless stick vacuum; seal and filter fitted at station S4."])
    ws.append([])
    for row in CSR3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 52, 16, 38, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: battery pack catch BPC5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Catch on the battery pack top shell of a cordless stick vacuum.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 40, 80, 30, 66, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BPC5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "csr3-routing.xlsx")
    make_pdf(DOCS / "bpc5-work-instruction.pdf")
