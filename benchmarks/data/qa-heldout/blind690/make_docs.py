"""Generate the Word and PDF documents of the blind690 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bck4-assembly.docx (python-docx: heading, a note, numbered List Number paragraphs,
no times, no predecessors, so document order) and docs/fkn8-work-instruction.pdf (fpdf2: title
and a ruled step table, times in minutes, After column).
The Markdown routing (llk6) and the numbered plain-text instruction (lal2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BCK4_PARAS = [
    "Mount clamp screw: hold the threaded clamp screw head down in the bench vise. Tool: bench vise. "
    "Part: 1 threaded clamp screw p16854 (base).",
    "Fit thrust washers: slide the two thrust washers onto the screw shank. Tool: washer pick. "
    "Part: 2 thrust washers p16855.",
    "Stake pressure pad: stake the brass pressure pad onto the screw tip. Tool: staking punch. "
    "Part: 1 brass pressure pad p16856.",
    "Deburr knob bore: ream and deburr the bore of the knob body. Tool: deburring tool. "
    "Part: 1 knob body p16857.",
    "Press knob body: press the knob body onto the knurled screw head until it bottoms. Tool: arbor press. "
    "Part: 1 knob body p16857.",
    "Laser mark arrow: laser mark the locking arrow on the knob face. Tool: laser marker.",
    "Thread check: run the knob through a test ball head socket and check that it turns freely over its "
    "full travel. Tool: test socket.",
]

FKN8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Fix knob housing", "Clamp the friction knob housing in the knob fixture", "knob fixture",
     "1 friction knob housing p16858 (base)", "0.5", ""),
    ("2", "Grease spindle", "Coat the thread of the friction spindle with PTFE grease", "grease dispenser",
     "1 friction spindle p16859; 1 PTFE grease p16846", "0.5", "1"),
    ("3", "Fit thrust washer", "Place the thrust washer in the housing counterbore", "washer pick",
     "1 thrust washer p16855", "0.5", "1"),
    ("4", "Screw in spindle", "Screw the greased spindle into the housing down onto the washer", "torque driver",
     "", "1.5", "2; 3"),
    ("5", "Lock spindle stop", "Drive the M3 socket screw that locks the spindle stop", "torque driver",
     "1 M3 socket screw p16843", "1", "4"),
    ("6", "Set friction", "Turn the spindle until the drag torque reads inside the limits", "torque gauge",
     "", "2", "5"),
    ("7", "Print friction scale", "Pad-print the friction scale around the knob rim", "pad printer",
     "", "1", "4"),
    ("8", "Final inspection", "Check the drag torque again and inspect the printed scale", "torque gauge",
     "", "1.5", "6; 7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ball head clamp knob BCK4 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cotton gloves, the knob bodies are anodised.")
    for text in BCK4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind690"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: friction control knob FKN8", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 84, 32, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FKN8_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bck4-assembly.docx")
    make_pdf(DOCS / "fkn8-work-instruction.pdf")
