"""Generate the Word and PDF documents of the blind617 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sqc4-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: the steps run in document order) and docs/kds7-work-instruction.pdf (fpdf2, heading
and a ruled step table, times in minutes). The Markdown table (sfl3) and the CSV routing sheet
(ksa5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SQC4_PARAS = [
    "Mount stem tube: clamp the stem tube upright in the collar fixture. Tool: collar fixture. "
    "Part: 1 stem tube p15647 (base).",
    "Slide clamp collar: slide the clamp collar over the top of the stem tube. Tool: collar fixture. "
    "Part: 1 clamp collar p15648.",
    "Fit cam lever: set the cam lever between the collar ears. Tool: lever pliers. "
    "Part: 1 cam lever p15649.",
    "Press cam pin: press the cam pin through the collar ears and the cam lever. Tool: pin press. "
    "Part: 1 cam pin p15656.",
    "Screw clamp nut: run the clamp nut onto the cam pin and set the preload. Tool: torque driver. "
    "Part: 1 clamp nut p15657.",
    "Clamp force check: close the cam lever and measure the clamping force on the tube. Tool: force gauge.",
]

KDS7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp leg housing", "Clamp the kickstand leg housing in the housing fixture", "housing fixture",
     "1 leg housing p15658 (base)", "0.5", ""),
    ("2", "Insert detent ball", "Drop the detent ball into the housing bore", "ball tweezers",
     "1 detent ball p15659", "0.5", "1"),
    ("3", "Hook return spring", "Hook the return spring onto the housing post", "spring hook",
     "1 return spring p15652", "1", "1"),
    ("4", "Screw cover plate", "Fit the cover plate over ball and spring and drive in both screws", "torque driver",
     "1 cover plate p15642; 2 M5 screws p15646", "1.5", "2; 3"),
    ("5", "Detent force check", "Swing the leg through the detent and measure the holding force", "force gauge",
     "", "2", "4"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stem clamp collar SQC4 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the collar fixture jaws for burrs before the shift.")
    for text in SQC4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind617"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: kickstand detent spring KDS7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in KDS7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sqc4-assembly.docx")
    make_pdf(DOCS / "kds7-work-instruction.pdf")
