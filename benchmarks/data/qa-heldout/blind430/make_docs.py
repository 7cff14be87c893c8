"""Generate the Excel and PDF documents of the blind430 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/rfl6-routing.xlsx (openpyxl: two title lines, a routing table with op codes 10-70,
times in seconds, a `Predecessors` column) and docs/lrc3-work-instruction.pdf (fpdf2: a heading
and a ruled step table, times in minutes, an `After` column). The Markdown routing (hcl4) and the
numbered plain-text instruction (puc9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RFL6_TITLE = [
    "Routing sheet: roller fairlead RFL6",
    "Bow fittings cell, bench 2",
]

RFL6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Mount base plate", "Place the fairlead base plate in the assembly jig, studs down.", "fairlead jig",
     "1 base plate p12526 (base)", 25, ""),
    (20, "Press roller bushings", "Press a bronze bushing into the bore of each roller.", "arbor press",
     "2 rollers p12527; 2 bronze bushings p12528", 70, "10"),
    (30, "Grease roller pins", "Coat both stainless pins with waterproof grease along their full length.", "grease brush",
     "2 stainless pins p12529; 1 waterproof grease p12530", 35, "20"),
    (40, "Fit side cheeks", "Stand the two side cheeks in the slots of the base plate and tap them home.", "soft mallet",
     "2 side cheeks p12531", 40, "10"),
    (50, "Insert rollers", "Hold each roller between the cheeks and press its pin through cheeks and roller.", "arbor press",
     "", 55, "30, 40"),
    (60, "Screw cheeks down", "Drive the four cap screws up through the base plate into the cheeks.", "torque wrench",
     "4 M6 cap screws p12532", 60, "50"),
    (70, "Spin check", "Turn each roller by hand and measure the end play between roller and cheek.", "feeler gauge",
     "", 30, "60"),
]

LRC3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp clutch housing", "Clamp the clutch housing in the bench vice with soft jaws", "bench vice",
     "1 clutch housing p12533 (base)", "0.5", ""),
    ("2", "Grease pivot bore", "Brush waterproof grease into the cam pivot bore", "grease brush",
     "1 waterproof grease p12530", "0.5", "1"),
    ("3", "Insert toothed cam", "Set the toothed cam in the housing and press the stainless pin through housing and cam",
     "arbor press", "1 toothed cam p12534; 1 stainless pin p12529", "1.5", "2"),
    ("4", "Fit deck gasket", "Lay the deck gasket on the underside of the housing and roll it down", "hand roller",
     "1 deck gasket p12522", "1", "1"),
    ("5", "Mount lever", "Set the lever arm on the cam spindle and secure it with the circlip", "circlip pliers",
     "1 lever arm p12535; 1 circlip p12536", "1", "3; 4"),
    ("6", "Hook return spring", "Hook the return spring between the lever arm and the housing post", "spring hook",
     "1 return spring p12537", "0.5", "5"),
    ("7", "Function test", "Close the lever on a test rope and pull it with the load tester; the cam must hold, "
     "then let go when the lever is opened", "load tester", "", "2", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    for line in RFL6_TITLE:
        ws.append([line])
    ws.append([])
    for row in RFL6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 16, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind430"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.set_creator("blind430")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: lever rope clutch LRC3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 88, 30, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LRC3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rfl6-routing.xlsx")
    make_pdf(DOCS / "lrc3-work-instruction.pdf")
