"""Generate the Word and PDF documents of the blind280 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/elc9-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
precedence: steps run in document order) and docs/plb6-work-instruction.pdf (fpdf2, heading and a
ruled step table, times in minutes). The Markdown table (rlk7) and the CSV sheet (drv4) are by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ELC9_PARAS = [
    "Mount release housing: clamp the release housing in the holding fixture. Tool: holding fixture. "
    "Part: 1 release housing p10034 (base).",
    "Insert cable pulley: push the cable pulley onto its axle in the housing. Tool: pulley mandrel. "
    "Part: 1 cable pulley p10035.",
    "Lubricate pulley: grease the pulley axle and the cable groove. Tool: grease gun. "
    "Part: 1 lock grease p10023.",
    "Fit release cable: lay the release cable in the groove and crimp the cable end. Tool: cable crimper. "
    "Part: 1 release cable p10036.",
    "Attach release handle: set the emergency release handle on the housing and tighten the two screws. "
    "Tool: torque wrench. Part: 1 release handle p10037, 2 M5 screws p10025.",
    "Pull test: pull the handle with the force gauge and check that the lock releases. Tool: force gauge.",
]

PLB6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp actuator body", "Clamp the actuator body in the holding fixture", "holding fixture",
     "1 actuator body p10038 (base)", "0.5", ""),
    ("2", "Press solenoid", "Press the locking solenoid into the body bore", "arbor press",
     "1 locking solenoid p10039", "1.5", "1"),
    ("3", "Fit position switch", "Screw the lock position switch to the body flank", "switch gauge",
     "1 lock position switch p10024", "1", "1"),
    ("4", "Solder leads", "Solder the solenoid and switch leads to the terminal board", "soldering iron",
     "", "2", "2; 3"),
    ("5", "Close body", "Fit the end cap and tighten the two screws", "torque wrench",
     "2 M5 screws p10025", "1", "4"),
    ("6", "Electrical test", "Energise the solenoid and check stroke and switch signal", "actuator test rig",
     "", "2.5", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Emergency release unit ELC9 — assembly instruction", level=1)
    doc.add_paragraph("Note: the release cable must not be kinked.")
    for text in ELC9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind280"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: plug door locking actuator PLB6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PLB6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "elc9-assembly.docx")
    make_pdf(DOCS / "plb6-work-instruction.pdf")
