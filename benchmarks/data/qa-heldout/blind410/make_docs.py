"""Generate the Excel and PDF documents of the blind410 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sdd29-routing.xlsx (openpyxl, title line and a routing table with op codes, times in seconds)
and docs/adp58-work-instruction.pdf (fpdf2, heading and a ruled step table, no times).
The Markdown table (pnc73) and the numbered plain-text list (gls46) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SDD29_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load damper housing", "Place the damper housing in the nest fixture, open end up.", "nest fixture",
     "1 damper housing p12189 (base)", 15, ""),
    (20, "Fit piston seal", "Roll the O-ring into the groove of the damper piston.", "O-ring tool",
     "1 damper piston p12190; 1 O-ring p12191", 30, "10"),
    (30, "Insert piston", "Push the sealed piston into the housing bore.", "piston insertion tool",
     "", 25, "20"),
    (40, "Fill damping oil", "Dose the silicone oil into the housing reservoir.", "oil dispenser",
     "1 silicone oil p12192", 40, "10"),
    (50, "Press end cap", "Press the end cap onto the housing and snap in the retaining ring.", "arbor press",
     "1 end cap p12183; 1 retaining ring p12185", 35, "30; 40"),
    (60, "Mount catcher", "Fasten the catcher to the piston rod end with two screws.", "hex key",
     "1 catcher p12194; 2 M4 screws p12188", 45, "50"),
    (70, "Stroke test", "Push the catcher through its full stroke and read the damping force.", "force gauge",
     "", 55, "60"),
]

ADP58_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Mount dashpot body", "Set the dashpot body in the holding fixture", "holding fixture",
     "1 dashpot body p12199 (base)", ""),
    ("2", "Fit piston cup", "Press the leather piston cup onto the plunger head", "cup press",
     "1 plunger p12187; 1 piston cup p12193", "1"),
    ("3", "Install adjusting screw", "Turn the adjusting screw into the vent port of the body", "hex key",
     "1 adjusting screw p12184", "1"),
    ("4", "Insert plunger", "Slide the cupped plunger into the body bore", "rod guide", "", "2"),
    ("5", "Set retaining ring", "Snap the retaining ring into the groove behind the plunger", "circlip pliers",
     "1 retaining ring p12185", "3; 4"),
    ("6", "Air leak test", "Push the plunger home and check the return damping on the leak tester",
     "leak tester", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Sliding door damper SDD29 - routing sheet"])
    ws.append([])
    for row in SDD29_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 58, 22, 42, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: air dashpot ADP58", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 90, 34, 70, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in ADP58_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sdd29-routing.xlsx")
    make_pdf(DOCS / "adp58-work-instruction.pdf")
