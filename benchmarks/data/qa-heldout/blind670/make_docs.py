"""Generate the Excel and PDF documents of the blind670 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bpl4-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-80, times in seconds, "Preceding ops") and docs/ksp2-work-instruction.pdf (fpdf2: a heading and
a ruled step table, step numbers, times in minutes, an After column).
The Markdown table (csp6) and the prose text (tpl8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BPL4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load lever arm", "Place the pedal lever arm in the lever fixture, pedal plate up.", "lever fixture",
     "1 pedal lever arm p16530 (base)", 15, ""),
    (20, "Press pivot bushings", "Press the two pivot bushings into the lever eye.", "arbor press",
     "2 pivot bushings p16531", 35, "10"),
    (30, "Insert pivot pin", "Drive the pivot pin through both bushings.", "rubber mallet",
     "1 pivot pin p16532", 20, "20"),
    (40, "Fit pedal pad", "Push the rubber pedal pad over the pedal plate until its lip snaps over the edge.", "",
     "1 pedal pad p16533", 25, "10"),
    (50, "Mount return spring", "Hook the return spring into the lever lug and the frame bracket.", "spring hook",
     "1 return spring p16534", 30, "30"),
    (60, "Set stop bolt", "Screw the stop bolt into the lever boss and lock it with the lock nut.", "torque wrench",
     "1 stop bolt p16535; 1 lock nut p16524", 40, "40"),
    (70, "Lubricate pivot", "Grease the pivot bushings through the lubrication bore.", "grease gun",
     "", 20, "50"),
    (80, "Pedal force test", "Measure the pedal travel and the return force on the test rig.", "pedal test rig",
     "", 55, "60; 70"),
]

KSP2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp top plate", "Clamp the forged top plate in the swivel fixture", "swivel fixture",
     "1 forged top plate p16528 (base)", "0.5", ""),
    ("2", "Grease raceway", "Fill the raceway groove of the top plate with bearing grease", "grease gun",
     "", "0.5", "1"),
    ("3", "Load steel balls", "Fill the greased raceway with the steel balls", "ball magnet",
     "32 steel balls p16522", "2", "2"),
    ("4", "Fit swivel ring", "Place the swivel ring over the balls, raceway down", "swivel fixture",
     "1 swivel ring p16529", "1", "3"),
    ("5", "Roll-form raceway lip", "Roll the outer lip of the top plate over the swivel ring to close the bearing",
     "roller forming head", "", "1.5", "4"),
    ("6", "Press dust seal", "Press the dust seal into the seal groove of the top plate", "seal driver",
     "1 dust seal p16526", "0.5", "1"),
    ("7", "Swivel test", "Turn the swivel ring by hand and under load; check torque and axial play",
     "swivel test stand", "", "1", "5; 6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BPL4"
    ws["A1"] = "Work instruction: forklift brake pedal lever BPL4"
    ws["A2"] = "Note: check the bushing bore for burrs before pressing."
    for r, row in enumerate(BPL4_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind670"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: kingpinless caster swivel plate KSP2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 84, 34, 56, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in KSP2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bpl4-routing.xlsx")
    make_pdf(DOCS / "ksp2-work-instruction.pdf")
