"""Generate the Word and PDF documents of the blind345 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qrc8-assembly.docx (python-docx: heading, a note, numbered List Number paragraphs, no times) and
docs/fhk2-work-instruction.pdf (fpdf2: heading and a ruled step table with op codes 10-60, times in minutes).
The Markdown table (fjl3) and the prose plain text (hsc5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QRC8_PARAS = [
    "Mount split collar: clamp the split collar in the collar fixture with the slot facing you. "
    "Tool: collar fixture. Part: 1 split collar p11113 (base).",
    "Press cam bushing: press the cam bushing into the upper collar ear. Tool: arbor press. "
    "Part: 1 cam bushing p11114. After: 1.",
    "Insert tension rod: tap the tension rod through both collar ears. Tool: rubber mallet. "
    "Part: 1 tension rod p11116. After: 1.",
    "Fit cam lever: set the cam lever on the bushing and hook its eye over the tension rod head. "
    "Tool: cam pin driver. Part: 1 cam lever p11115. After: 2, 3.",
    "Fit retaining clip: snap the retaining clip onto the free end of the tension rod. Tool: circlip pliers. "
    "Part: 1 retaining clip p11107. After: 4.",
    "Adjust closing force: close the lever on the test mandrel and set the closing force with the rod. "
    "Tool: force gauge. After: 5.",
]

FHK2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("10", "Clamp hook plate", "Clamp the hook plate in the hook fixture", "hook fixture",
     "1 hook plate p11117 (base)", "0.5", ""),
    ("20", "Mount catch hook", "Press the catch hook onto its pivot pin", "arbor press",
     "1 catch hook p11118", "1.5", "10"),
    ("30", "Fit hook spring", "Hang the hook spring between the hook tail and the plate lug", "spring hook",
     "1 hook spring p11119", "1", "20"),
    ("40", "Set mounting bolts", "Put the two mounting bolts through the plate holes", "hex key",
     "2 M6 clamp bolts p11111", "0.5", "10"),
    ("50", "Tighten pivot nut", "Run the lock nut onto the pivot pin and tighten it", "nut runner",
     "1 M8 lock nut p11106", "1", "30; 40"),
    ("60", "Engagement test", "Check hook engagement depth and spring return with the gauge", "hook gauge", "", "2", "50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stem quick-release clamp QRC8 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the lever closing force on every unit.")
    for text in QRC8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind345"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: stem fold hook FHK2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 84, 30, 60, 20, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FHK2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "qrc8-assembly.docx")
    make_pdf(DOCS / "fhk2-work-instruction.pdf")
