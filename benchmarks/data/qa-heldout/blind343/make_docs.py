"""Generate the Excel and PDF documents of the blind343 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qlp2-routing.xlsx (openpyxl: title row, note row, a routing table with op codes 10-80,
times in seconds as numbers, predecessors by op code) and docs/rsw7-work-instruction.pdf (fpdf2:
a heading and a ruled step table, times in minutes). The Markdown table (hpp4) and the prose
instruction (nsw5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QLP2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load pump body", "Place the quick-lift pump body in the housing fixture, bores up.",
     "housing fixture", "1 quick-lift pump body p11067 (base)", 25, ""),
    (20, "Press piston seals", "Press a piston seal into the main bore and one into the quick-lift bore.",
     "seal press", "2 piston seals p11061", 55, "10"),
    (30, "Insert pistons", "Oil the main piston and the quick-lift piston and slide each into its bore.",
     "piston guide sleeve", "1 main piston p11068; 1 quick-lift piston p11069", 70, "20"),
    (40, "Fit check balls", "Drop the three steel balls into the check valve seats of the valve block.",
     "ball magnet", "3 steel balls p11063", 30, "10"),
    (50, "Install bypass valve", "Screw the bypass valve into the valve block and tighten it to 20 Nm.",
     "torque wrench", "1 bypass valve p11070", 45, "40"),
    (60, "Bolt piston cover", "Set the piston cover over both bores and tighten the four cap screws crosswise.",
     "torque wrench", "1 piston cover p11071; 4 M6 cap screws p11072", 60, "30; 50"),
    (70, "Fill hydraulic oil", "Fill hydraulic oil to the level mark and bleed both circuits.",
     "oil filling station", "1 hydraulic oil charge p11066", 90, "60"),
    (80, "Pressure test", "Run both pistons to full stroke under test load and check the block for leaks.",
     "pressure test rig", "", 120, "70"),
]

RSW7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp wheel rim", "Clamp the rubber-tyred wheel rim in the hub fixture", "hub fixture",
     "1 wheel rim p11078 (base)", "0.5", ""),
    ("2", "Press bearings", "Press both ball bearings into the rim bore", "bearing press",
     "2 ball bearings p11075", "1", "1"),
    ("3", "Fit dust caps", "Press a dust cap over the outer face of each bearing", "seal press",
     "2 dust caps p11079", "0.75", "2"),
    ("4", "Fit hub cover", "Set the hub cover on the rim face and drive in the four screws", "torque wrench",
     "1 hub cover p11073; 4 M6 cap screws p11072", "1.5", "1"),
    ("5", "Insert axle", "Push the steering axle through the bearings and the hub cover", "axle press",
     "1 steering axle p11076", "1", "3; 4"),
    ("6", "Fit circlips", "Snap a circlip into the groove at each axle end", "circlip pliers",
     "2 circlips p11077", "0.5", "5"),
    ("7", "Runout check", "Spin the wheel on the test stand and measure the radial runout", "spin test stand",
     "", "2", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "QLP2"
    ws.append(["Routing sheet: quick-lift pump unit QLP2"])
    ws.append(["Note: the quick-lift piston raises the forks in three strokes up to 150 kg."])
    ws.append([])
    for row in QLP2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: rubber steering wheel RSW7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 84, 32, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in RSW7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "qlp2-routing.xlsx")
    make_pdf(DOCS / "rsw7-work-instruction.pdf")
