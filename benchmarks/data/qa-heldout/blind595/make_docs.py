"""Generate the Excel and PDF documents of the blind595 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hgt7-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-80, times in seconds, preceding ops) and docs/dfl9-work-instruction.pdf (fpdf2: a heading and a
ruled step table, times in minutes). The Markdown table (dlv4) and the numbered plain-text
instruction (hss3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HGT7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (s)", "Preceding ops")
HGT7_ROWS = [
    (10, "Load gate frame", "Put the hopper gate frame in the gate nest.", "gate nest",
     "1 gate frame p15270 (base)", 15, ""),
    (20, "Insert slide plate", "Slide the stainless slide plate into the frame rails.", "rail guide",
     "1 slide plate p15271", 30, "10"),
    (30, "Grease rails", "Brush food-grade grease on both rails and wipe off the excess.", "grease brush",
     "1 food-grade grease p15272", 20, "20"),
    (40, "Press detent ball", "Set the detent spring in the frame bore and press the detent ball in over it.",
     "arbor press", "1 detent spring p15275; 1 detent ball p15274", 35, "10"),
    (50, "Fit gate knob", "Screw the gate knob onto the slide plate stud and tighten it.", "torque driver",
     "1 gate knob p15273", 25, "30"),
    (60, "Mount hopper collar", "Place the hopper collar on the frame and drive in the four screws.",
     "torque driver", "1 hopper collar p15276; 4 M4 screws p15265", 50, "40; 50"),
    (70, "Fit collar gasket", "Roll the silicone gasket into the groove of the collar.", "gasket roller",
     "1 collar gasket p15277", 30, "60"),
    (80, "Gate function check", "Open and close the gate ten times; the detent must click at both ends.",
     "", "", 40, "70"),
]

DFL9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp doser chamber", "Clamp the doser chamber in the lever fixture", "lever fixture",
     "1 doser chamber p15268 (base)", "0.5", ""),
    ("2", "Press pivot bushings", "Press a pivot bushing into each side wall of the chamber", "arbor press",
     "2 pivot bushings p15261", "1", "1"),
    ("3", "Fit return spring", "Hook the return spring onto the chamber peg", "spring hook",
     "1 return spring p15263", "0.5", "1"),
    ("4", "Insert sweep flap", "Set the sweep flap between the bushings and hook the spring onto its arm",
     "flap pliers", "1 sweep flap p15269", "1.5", "2; 3"),
    ("5", "Screw flap cover", "Put the flap cover on the chamber and drive in both screws", "torque driver",
     "1 flap cover p15267; 2 M4 screws p15265", "1", "4"),
    ("6", "Adjust dose stop", "Turn the dose stop screw until the flap passes 7 g and lock it", "hex key",
     "", "2", "4"),
    ("7", "Sweep test", "Cycle the flap 20 times over the dose scale and check the dose", "dose scale",
     "", "2", "5; 6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "HGT7"
    ws["A1"] = "Hopper gate HGT7 - routing sheet"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: food-contact parts, wear clean gloves."
    ws.append([])
    ws.append(list(HGT7_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in HGT7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 62, 16, 40, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: doser flap DFL9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 84, 28, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DFL9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hgt7-routing.xlsx")
    make_pdf(DOCS / "dfl9-work-instruction.pdf")
