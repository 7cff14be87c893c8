"""Generate the Excel and PDF documents of the blind646 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/smx27-routing.xlsx (openpyxl: title and note above a step table with op codes 10-70,
times in minutes, a Preceding ops column) and docs/tsc19-work-instruction.pdf (fpdf2: heading,
a note line and a ruled step table, times mixed "s" and "min", an After column).
The Markdown table (pbd14) and the prose text (dkn8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SMX27_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Place cartridge body", "Place the cartridge body in the nest, seat side up.", "cartridge nest",
     "1 cartridge body p16129 (base)", 0.5, None),
    (20, "Insert fixed disc", "Insert the fixed ceramic disc into the body, notches on the lugs.", "disc gripper",
     "1 fixed ceramic disc p16130", 0.75, "10"),
    (30, "Lay moving disc", "Lay the moving ceramic disc on the fixed disc, polished faces together.", "disc gripper",
     "1 moving ceramic disc p16131", 0.75, "20"),
    (40, "Fit base O-rings", "Roll the three O-rings into the grooves at the base of the body.", "O-ring cone",
     "3 EPDM O-rings p16120", 1, "10"),
    (50, "Insert lever spindle", "Press the lever spindle into the body until it engages the moving disc.",
     "spindle press", "1 lever spindle p16132", 1, "30; 40"),
    (60, "Tighten cap nut", "Screw the brass cap nut onto the body and tighten it to 12 Nm.", "torque wrench",
     "1 brass cap nut p16133", 1.5, "50"),
    (70, "Leak test", "Pressurise the cartridge to 16 bar in both lever positions and check for leaks.",
     "flow test rig", None, 2.5, "60"),
]

TSC19_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    ("1", "Load cartridge housing", "Load the cartridge housing in the housing fixture", "housing fixture",
     "1 cartridge housing p16123 (base)", "20 s", ""),
    ("2", "Press wax element", "Press the wax thermostat element into the housing bore", "element press",
     "1 wax thermostat element p16124", "45 s", "1"),
    ("3", "Fit return spring", "Compress the return spring and set it on the element", "spring compressor",
     "1 return spring p16125", "30 s", "2"),
    ("4", "Insert shuttle", "Insert the brass shuttle over the spring", "shuttle pliers",
     "1 brass shuttle p16126", "1 min", "3"),
    ("5", "Fit O-rings", "Roll both O-rings onto the outside of the housing", "O-ring cone",
     "2 EPDM O-rings p16120", "50 s", "1"),
    ("6", "Screw in spindle head", "Screw the spindle head into the housing and tighten it to 8 Nm", "torque wrench",
     "1 spindle head p16127", "1.5 min", "4; 5"),
    ("7", "Set temperature stop", "Fit the temperature stop ring at the 38 C position", "stop setting gauge",
     "1 temperature stop ring p16128", "35 s", "6"),
    ("8", "Flow and temperature test", "Run hot and cold water and check the mixed outlet temperature",
     "flow test rig", "", "2 min", "7"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Single-lever shower mixer cartridge SMX27"
    ws["A2"] = "Note: grease the ceramic discs with silicone grease before assembly."
    for r, row in enumerate(SMX27_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind646"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: thermostatic shower cartridge TSC19", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 8, "Note: wear cut-resistant gloves when handling the spring.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 44, 80, 34, 60, 16, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TSC19_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "smx27-routing.xlsx")
    make_pdf(DOCS / "tsc19-work-instruction.pdf")
