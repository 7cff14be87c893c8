"""Generate the Excel and PDF documents of the blind582 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psf6-routing.xlsx (openpyxl: a title row, a revision note row, then a routing table with
op codes 10-80, times in minutes under a "Std. time (min)" header, predecessors by op code) and
docs/psp3-work-instruction.pdf (fpdf2: title, a note line and a ruled step table with an After
column and no time column). The Markdown table (pjp4) and the numbered text (tsf2) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSF6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops")
PSF6_ROWS = [
    (10, "Load fork weldment", "Place the steering fork weldment in the fork fixture, king pin bore up.",
     "fork fixture", "1 fork weldment p15046 (base)", 0.5, None),
    (20, "Press king pin bushing", "Press the bronze bushing into the king pin bore.",
     "arbor press", "1 king pin bushing p15047", 0.75, 10),
    (30, "Install wheel axle", "Tap the wheel axle through the bores of both fork legs.",
     "rubber mallet", "1 wheel axle p15048", 0.5, 10),
    (40, "Mount steer wheel", "Fit both wheel bearings into the steer wheel hub and set the wheel on the axle.",
     "rubber mallet", "1 steer wheel p15049; 2 wheel bearings p15050", 1.5, 30),
    (50, "Fit axle circlips", "Fit a circlip in the groove at each end of the axle.",
     "circlip pliers", "2 circlips p15045", 0.75, 40),
    (60, "Insert king pin", "Press the king pin through the bushing until the collar seats.",
     "arbor press", "1 king pin p15051", 0.5, 20),
    (70, "Screw in grease nipple", "Screw the grease nipple into the king pin boss.",
     "torque wrench", "1 grease nipple p15052", 0.25, 60),
    (80, "Grease and spin check", "Grease the king pin through the nipple and spin the wheel by hand; it must turn freely.",
     "grease gun", None, 1, "50; 70"),
]

PSP3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp piston body", "Clamp the stacker piston body in the soft-jaw vise", "soft-jaw vise",
     "1 stacker piston body p15058 (base)", ""),
    ("2", "Fit U-cup seals", "Work a U-cup seal into each of the two piston grooves", "seal pick",
     "2 U-cup seals p15041", "1"),
    ("3", "Check entry chamfer", "Gauge the lead-in chamfer at the piston nose for burrs", "chamfer gauge",
     "", "1"),
    ("4", "Fit backup rings", "Slide a backup ring in behind each U-cup seal, on the low-pressure side", "seal pick",
     "2 backup rings p15059", "2"),
    ("5", "Install circlip", "Snap the circlip into the groove at the piston head", "circlip pliers",
     "1 circlip p15045", "3; 4"),
    ("6", "Leak test", "Pressurise the piston in the leak test rig and hold; no pressure drop allowed",
     "leak test rig", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Pallet jack steering fork PSF6"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Revision: C"
    ws.append([])
    ws.append(list(PSF6_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in PSF6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 16, 44, 15, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind582"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pallet stacker pump piston PSP3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: oil every seal with clean hydraulic oil before fitting.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 95, 34, 62, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PSP3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "psf6-routing.xlsx")
    make_pdf(DOCS / "psp3-work-instruction.pdf")
