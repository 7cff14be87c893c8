"""Generate the Word and PDF documents of the blind239 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sds2-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/agh5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (pgb3) and the numbered plain text (klc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SDS2_PARAS = [
    "Mount spindle tube: clamp the spindle tube in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 spindle tube p1952 (base).",
    "Insert locking balls: drop the two locking balls into the slots of the tube. Tool: ball tweezers. "
    "Part: 2 locking balls p1953. After: 1.",
    "Fit locking sleeve: slide the locking sleeve with its spring over the tube. Tool: assembly fixture. "
    "Part: 1 locking sleeve p1954, 1 sleeve spring p1955. After: 2.",
    "Set retaining ring: snap the retaining ring into the groove behind the sleeve. Tool: circlip pliers. "
    "Part: 1 retaining ring p1956. After: 3.",
    "Push on dust cap: push the rubber dust cap onto the nose of the tube. Tool: cap mandrel. "
    "Part: 1 dust cap p1957. After: 4.",
    "Lock test: insert a test bit, check that it locks, then pull the sleeve back and check that it releases. "
    "Tool: SDS test bit. After: 5.",
]

AGH5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp gear housing", "Clamp the gear head housing in the gearbox fixture", "gearbox fixture",
     "1 gear head housing p1958 (base)", "0.5", ""),
    ("2", "Press spindle bearing", "Press the ball bearing onto the spindle seat", "arbor press",
     "1 ball bearing 6000 p1943", "1", "1"),
    ("3", "Set bevel gear", "Fit the bevel gear on the spindle and secure it with the retaining ring",
     "circlip pliers", "1 bevel gear p1959; 1 retaining ring p1956", "1.5", "2"),
    ("4", "Grease gear chamber", "Fill the gear chamber with gear grease", "grease dispenser",
     "1 gear grease p1946", "1", "1"),
    ("5", "Close bearing flange", "Fit the bearing flange and tighten the four M4 screws", "torque driver",
     "4 M4 screws p1945", "2", "3; 4"),
    ("6", "Noise test", "Run the head at no-load speed and check the gear noise", "gearbox test stand", "", "2.5", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("SDS-plus tool holder SDS2 — assembly instruction", level=1)
    for text in SDS2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind239"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: angle grinder gear head AGH5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in AGH5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sds2-assembly.docx")
    make_pdf(DOCS / "agh5-work-instruction.pdf")
