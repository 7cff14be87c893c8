"""Generate the Word and PDF documents of the blind124 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dls8-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/gsh3-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (scr4) and the CSV routing sheet (hrb2) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DLS8_PARAS = [
    "Mount switch housing: place the switch housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 switch housing p1470 (base).",
    "Insert contact bridge: press the contact bridge into the housing guide. Tool: contact pliers. "
    "Part: 1 contact bridge p1471.",
    "Fit return spring: set the return spring behind the contact bridge. Tool: spring hook. "
    "Part: 1 return spring p1472.",
    "Install terminal screws: drive the three terminal screws into the contact block. Tool: torque screwdriver. "
    "Part: 3 terminal screws p1473.",
    "Secure actuator shaft: slide the actuator shaft into the housing and lock it with the retaining ring. "
    "Tool: circlip pliers. Part: 1 actuator shaft p1474, 1 retaining ring p1453.",
    "Close cover: put the switch cover on and tighten the two cover screws. Tool: torque screwdriver. "
    "Part: 1 switch cover p1475, 2 cover screws p1476.",
    "Continuity test: operate the actuator and check that the contacts open and close. Tool: multimeter.",
]

GSH3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp shoe base", "Clamp the shoe base in the guide shoe fixture", "shoe fixture",
     "1 shoe base p1480 (base)", "0.5", ""),
    ("2", "Insert guide liner", "Push the nylon guide liner into the shoe channel", "liner press",
     "1 guide liner p1481", "1.5", "1"),
    ("3", "Fit damping springs", "Set the four damping springs in the base pockets", "spring hook",
     "4 damping springs p1482", "1", "1"),
    ("4", "Mount shoe housing", "Press the shoe housing down over the springs and the liner", "arbor press",
     "1 shoe housing p1483", "2", "2; 3"),
    ("5", "Bolt frame plate", "Bolt the housing to the car frame plate with two bolts", "torque wrench",
     "1 frame plate p1484; 2 M8 hex bolts p1464", "1.5", "4"),
    ("6", "Gauge liner gap", "Check the gap between liner and rail blade", "go/no-go gauge", "", "1", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Door lock switch DLS8 — assembly instruction", level=1)
    doc.add_paragraph("Note: landing door interlock, safety-relevant; sign the traveller after the test.")
    for text in DLS8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind124"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: elevator guide shoe GSH3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in GSH3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dls8-assembly.docx")
    make_pdf(DOCS / "gsh3-work-instruction.pdf")
