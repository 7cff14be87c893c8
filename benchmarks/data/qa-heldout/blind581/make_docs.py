"""Generate the Word and PDF documents of the blind581 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bsh62-assembly.docx (python-docx: a heading, a note line and a step table with an
After column, no times) and docs/dds24-work-instruction.pdf (fpdf2: a heading and a ruled step
table, times in minutes, no predecessors, so the steps follow document order).
The Markdown table (msh58) and the numbered plain-text instruction (dhs37) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BSH62_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp hub housing", "Clamp the hub housing in the hub fixture, inlet up.", "hub fixture",
     "1 hub housing p15027 (base)", ""),
    ("2", "Press bearing bush", "Press the bearing bush into the housing bore.", "hub press",
     "1 bearing bush p15021", "1"),
    ("3", "Insert check valve", "Drop the check valve into the inlet channel, ball side first.", "tweezers",
     "1 check valve p15028", "1"),
    ("4", "Fit O-ring", "Roll the O-ring over the inlet spigot into its groove.", "O-ring cone",
     "1 O-ring p15029", "3"),
    ("5", "Weld spray arm", "Ultrasonically weld the spray arm onto the hub collar.", "ultrasonic welder",
     "1 spray arm p15030", "2; 4"),
    ("6", "Leak test", "Pressurise the hub with water at 0.5 bar and check for leaks.", "leak test rig",
     "", "5"),
    ("7", "Laser mark date code", "Mark the date code on the hub collar.", "laser marker", "", "6"),
]

DDS24_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    ("1", "Clamp hinge arm", "Clamp the hinge arm in the hinge fixture", "hinge fixture",
     "1 hinge arm p15036 (base)", "0.5"),
    ("2", "Press hinge pin", "Press the hinge pin through the arm knuckle", "pin press",
     "1 hinge pin p15037", "1"),
    ("3", "Wind torsion spring", "Wind the torsion spring onto the hinge pin and set its leg behind the stop",
     "spring winder", "1 torsion spring p15038", "1.5"),
    ("4", "Insert damper", "Push the damper cylinder into the arm pocket", "pin press",
     "1 damper cylinder p15039", "0.5"),
    ("5", "Fix mounting screws", "Drive the four M4 screws through the hinge plate", "torque screwdriver",
     "4 M4 screws p15035", "2"),
    ("6", "Cycle test", "Open and close the hinge 20 times and check the closing torque", "hinge cycle tester",
     "", "3"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bottom spray arm hub BSH62 — assembly instruction", level=1)
    doc.add_paragraph("Note: no standard times are set for this hub yet.")
    table = doc.add_table(rows=len(BSH62_ROWS), cols=len(BSH62_ROWS[0]))
    table.style = "Table Grid"
    for i, row in enumerate(BSH62_ROWS):
        for j, cell in enumerate(row):
            table.cell(i, j).text = cell
    doc.core_properties.author = "blind581"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: damped door hinge spring DDS24", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 95, 36, 60, 20), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DDS24_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bsh62-assembly.docx")
    make_pdf(DOCS / "dds24-work-instruction.pdf")
