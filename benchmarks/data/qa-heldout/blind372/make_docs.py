"""Generate the Word and PDF documents of the blind372 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fdh3-assembly.docx (python-docx: heading, a note line, numbered Word-list paragraphs,
no times, no predecessors: document order) and docs/idv7-work-instruction.pdf (fpdf2: heading and
a ruled step table, times in minutes, After column). The Markdown table (rdh5) and the numbered
plain-text document (imv9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FDH3_PARAS = [
    "Mount hinge plate: clamp the hinge plate in the hinge fixture with the pivot boss up. "
    "Tool: hinge fixture. Part: 1 hinge plate p11554 (base).",
    "Fit nylon washer: slip the nylon washer over the pivot boss. Tool: washer applicator. "
    "Part: 1 nylon washer p11556.",
    "Grease pivot boss: apply a ring of grease around the pivot boss and on the washer face. "
    "Tool: grease dispenser.",
    "Press pivot pin: press the pivot pin into the boss until it sits flush. Tool: arbor press. "
    "Part: 1 pivot pin p11555.",
    "Attach door stop: place the door stop on the plate and drive in the two screws. Tool: torque driver. "
    "Part: 1 door stop p11557, 2 M5 hex screws p11545.",
    "Check stop angle: swing a test door on the pin and read the opening angle at the stop. Tool: angle gauge.",
    "Apply label: print the hinge label and stick it on the back of the plate. Tool: label printer.",
]

IDV7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load housing", "Place the diverter housing in the valve nest, outlets down", "valve nest",
     "1 diverter housing p11558 (base)", "0.5", ""),
    ("2", "Fit bore O-rings", "Roll the three O-rings into the grooves of the spool bore", "O-ring tool",
     "3 O-rings p11553", "1.5", "1"),
    ("3", "Insert spool", "Push the diverter spool through the O-rings to its stop", "spool pusher",
     "1 diverter spool p11559", "1", "2"),
    ("4", "Mount solenoid coil", "Set the solenoid coil on the housing tower and screw it down", "torque driver",
     "1 solenoid coil p11550", "1", "1"),
    ("5", "Crimp coil leads", "Crimp the two coil leads into the connector housing", "crimping pliers",
     "", "0.5", "4"),
    ("6", "Flow test", "Switch the coil on and off and check that water reaches each outlet in turn",
     "flow test bench", "", "2", "3; 5"),
    ("7", "Leak test", "Pressurise both outlets and check for leaks at the spool and the housing", "leak tester",
     "", "1.5", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Freezer door hinge FDH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only the food-safe grease from the blue cartridge.")
    for text in FDH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind372"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: ice maker diverter valve IDV7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 84, 32, 60, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in IDV7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fdh3-assembly.docx")
    make_pdf(DOCS / "idv7-work-instruction.pdf")
