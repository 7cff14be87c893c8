"""Generate the Word and PDF documents of the blind489 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsp6-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/ats4-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (rkt3) and the prose text (dkt2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSP6_PARAS = [
    "Clamp stopper: clamp the rubber stopper in the stopper fixture, flat face down. Tool: stopper fixture. "
    "Part: 1 rubber stopper p13513 (base).",
    "Press stem: press the threaded stem into the core of the stopper. Tool: arbor press. "
    "Part: 1 threaded stem p13514. After: 1.",
    "Trim flash: trim the moulding flash off the stopper lip. Tool: trimming knife. After: 1.",
    "Tighten retaining nut: run the retaining nut onto the stem end inside the stopper and tighten it. "
    "Tool: socket driver. Part: 1 retaining nut p13515. After: 2, 3.",
    "Thread jam nut: turn the jam nut onto the stem up to the stopper. Tool: nut runner. "
    "Part: 1 jam nut p13516. After: 4.",
    "Gauge thread: screw the thread gauge over the stem to check the thread. Tool: thread gauge. After: 5.",
]

ATS4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp housing", "Clamp the stopper housing in the stopper fixture", "stopper fixture",
     "1 stopper housing p13517 (base)", "0.5", ""),
    ("2", "Insert urethane plug", "Press the urethane plug into the housing cup", "plug press",
     "1 urethane plug p13518", "1", "1"),
    ("3", "Fit adjuster stem", "Screw the adjuster stem into the housing thread", "hex key",
     "1 adjuster stem p13519", "1.5", "1"),
    ("4", "Set stem height", "Set the stem protrusion to 35 mm", "height gauge", "", "0.5", "3"),
    ("5", "Thread jam nuts", "Run both jam nuts onto the stem", "nut runner", "2 jam nuts p13516", "1", "2; 4"),
    ("6", "Torque jam nuts", "Lock the jam nuts against each other to the set torque", "torque wrench", "", "1", "5"),
    ("7", "Thread check", "Check the stem thread with the thread gauge", "thread gauge", "", "0.5", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Toe stop TSP6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when trimming.")
    for text in TSP6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind489"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: adjustable toe stop ATS4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in ATS4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsp6-assembly.docx")
    make_pdf(DOCS / "ats4-work-instruction.pdf")
