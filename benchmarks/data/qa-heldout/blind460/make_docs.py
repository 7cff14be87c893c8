"""Generate the Excel and PDF documents of the blind460 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wba3-routing.xlsx (openpyxl: title row, note row, step table with op codes 10-80,
`Time (s)` as numbers, `Preceding ops`) and docs/dtp7-work-instruction.pdf (fpdf2: heading and a
ruled step table with an After column, no times). The Markdown table (frt5) and the numbered
plain text (jbr2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WBA3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load brake base", "Place the brake base plate in the brake nest.", "brake nest",
     "1 brake base plate p13026 (base)", 15, ""),
    (20, "Bend brake arms", "Bend both brake arms to the 110 mm width setting.", "arm bending jig",
     "2 brake arms p13027", 50, "10"),
    (30, "Insert torsion spring", "Compress the torsion spring and set it into the base pocket.", "spring compressor",
     "1 torsion spring p13028", 35, "10"),
    (40, "Press pivot pins", "Press the pivot pins through the arm eyes and the base.", "pin press",
     "2 pivot pins p13029", 30, "20; 30"),
    (50, "Mount step-in pedal", "Clip the step-in pedal onto the arm ends.", "snap fixture",
     "1 step-in pedal p13031", 20, "40"),
    (60, "Fit rubber brake pads", "Push a rubber pad onto each arm tip.", "pad press",
     "2 rubber brake pads p13032", 25, "20"),
    (70, "Screw mounting plate", "Fasten the mounting plate to the base with the two screws.", "torque driver",
     "1 mounting plate p13033; 2 M5 screws p13030", 40, "50; 60"),
    (80, "Cycle test", "Press the pedal down 20 times and check that both arms spring back.", "brake cycle tester",
     "", 60, "70"),
]

DTP7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp toe chassis", "Clamp the demo toe chassis in the binding fixture", "binding fixture",
     "1 toe chassis p13034 (base)", ""),
    ("2", "Insert main spring", "Compress the main spring into the chassis bore", "spring compressor",
     "1 main spring p13021", "1"),
    ("3", "Fit length slider", "Slide the sole-length slider onto the chassis rails", "slider gauge",
     "1 sole-length slider p13035", "1"),
    ("4", "Thread release screw", "Turn the release screw into the spring cap", "hex key",
     "1 release screw p13036", "2"),
    ("5", "Hang toe wings", "Set both toe wings on the chassis and press in the pivot pins", "pin press",
     "2 toe wings p13022; 2 pivot pins p13029", "3; 4"),
    ("6", "Snap scale window", "Snap the DIN scale window into the cover", "snap fixture",
     "1 DIN scale window p13037", "5"),
    ("7", "Release check", "Check the release value on the tester at DIN 5", "release tester", "", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "WBA3"
    ws.append(["Routing: wide ski brake WBA3"])
    ws.append(["Brake arm set for skis 100-115 mm wide. Times in seconds."])
    ws.append([])
    for row in WBA3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 42, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: rental demo toe piece DTP7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 84, 32, 70, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DTP7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wba3-routing.xlsx")
    make_pdf(DOCS / "dtp7-work-instruction.pdf")
