"""Generate the Excel and PDF documents of the blind548 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dxg54-routing.xlsx (openpyxl: a title row, a blank row, then a routing table with op codes
10-80, times in seconds and a Preceding ops column) and docs/srm38-work-instruction.pdf (fpdf2: a title
line and a ruled step table with an After column and no time column).
The Markdown table (pur58) and the prose text (tfr63) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DXG54_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load gate frame", "Place the gate frame in the gate nest, hinge lugs up.", "gate nest",
     "1 gate frame p14490 (base)", 15, None),
    (20, "Insert pivot pin", "Press the pivot pin through both hinge lugs of the frame.", "arbor press",
     "1 pivot pin p14491", 30, "10"),
    (30, "Fit torsion spring", "Hook the torsion spring over the pivot pin and set its leg in the frame notch.",
     "spring hook", "1 torsion spring p14492", 40, "20"),
    (40, "Snap gate flap", "Snap the gate flap into the frame bearings until both sides click.", "snap fixture",
     "1 gate flap p14493", 25, "10"),
    (50, "Secure pivot pin", "Lock both ends of the pivot pin with an E-ring each.", "E-ring applicator",
     "2 E-rings p14484", 35, "30; 40"),
    (60, "Attach solenoid", "Set the gate solenoid on its bracket and drive in the two screws.", "torque driver",
     "1 gate solenoid p14494; 2 M3 self-tapping screws p14495", 50, "50"),
    (70, "Route solenoid lead", "Lay the solenoid lead along the frame clips and tie it off.", "cable tie gun",
     "1 cable tie p14496", 20, "60"),
    (80, "Function test", "Pulse the solenoid on the rig and check the flap flips fully both ways.", "gate test rig",
     None, 45, "70"),
]

SRM38_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp holder bracket", "Clamp the holder bracket in the assembly fixture", "assembly fixture",
     "1 holder bracket p14486 (base)", ""),
    ("2", "Fit torque limiter", "Push the torque limiter onto the separation roller shaft", "arbor press",
     "1 torque limiter p14487; 1 separation roller p14488", "1"),
    ("3", "Hook pressure spring", "Hook the pressure spring onto the bracket post", "spring hook",
     "1 pressure spring p14489", "1"),
    ("4", "Seat roller in bracket", "Lay the roller into the bracket on its two bearing bushings",
     "assembly fixture", "2 bearing bushings p14497", "2"),
    ("5", "Screw cover plate", "Put the cover plate on and tighten both screws", "torque driver",
     "1 cover plate p14498; 2 M3 self-tapping screws p14495", "3; 4"),
    ("6", "Check drag torque", "Measure the torque needed to turn the separation roller", "torque gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Duplex gate DXG54"])
    ws.append([])
    for row in DXG54_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 50, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: separation roller module SRM38", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 86, 34, 82, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SRM38_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dxg54-routing.xlsx")
    make_pdf(DOCS / "srm38-work-instruction.pdf")
