"""Generate the Word and PDF documents of the blind198 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tbp8-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/lrt2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in seconds, no
predecessor column: steps run in document order). The Markdown table (dch4) is written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBP8_PARAS = [
    "Mount base channel: clamp the aluminium base channel in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 base channel p7670 (base).",
    "Install push pad: tap the push pad into the channel guides. Tool: rubber mallet. "
    "Part: 1 push pad p7671. After: 1.",
    "Fit return springs: hook both return springs between pad and channel. Tool: spring hook. "
    "Part: 2 return springs p7672. After: 1.",
    "Mount bell cranks: set the two bell cranks on their pivots and drive in the four screws. Tool: torque driver. "
    "Part: 2 bell cranks p7673, 4 M5 screws p7666. After: 2, 3.",
    "Attach latch retractor: bolt the latch retractor assembly to the bell crank links. Tool: torque driver. "
    "Part: 1 latch retractor assembly p7674. After: 4.",
    "Snap end caps: press the two plastic end caps onto the channel ends. Tool: assembly fixture. "
    "Part: 2 end caps p7675. After: 5.",
    "Function check: push the bar and check that the latch retracts fully. Tool: force gauge. After: 6.",
]

LRT2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    ("1", "Load retractor housing", "Place the retractor housing in the retractor nest", "retractor nest",
     "1 retractor housing p7680 (base)", "15"),
    ("2", "Grease slide track", "Apply grease along the slide track of the housing", "grease gun",
     "1 grease cartridge p7687", "20"),
    ("3", "Insert slide", "Drop the retractor slide into the greased track", "slide gauge",
     "1 retractor slide p7681", "30"),
    ("4", "Hook tension spring", "Hook the tension spring between slide and housing post", "spring hook",
     "1 tension spring p7682", "25"),
    ("5", "Fit cam lever", "Set the cam lever on the slide and press in the lever pin", "pin press",
     "1 cam lever p7683; 1 lever pin p7684", "40"),
    ("6", "Screw cover plate", "Close the housing with the cover plate and two screws", "torque driver",
     "1 cover plate p7685; 2 M4 screws p7686", "35"),
    ("7", "Stroke test", "Pull the cam lever through full stroke and record the force", "force gauge", "", "50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Touch bar panic device TBP8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the channel.")
    for text in TBP8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind198"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: latch retractor LRT2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 86, 34, 66, 18), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LRT2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tbp8-assembly.docx")
    make_pdf(DOCS / "lrt2-work-instruction.pdf")
