"""Generate the Word document of the blind197 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bck8-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times, no
After: the steps follow in document order). The Markdown table (csw3) and the numbered text (msb5)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BCK8_PARAS = [
    "Mount balance cock: lay the balance cock upside down in the movement holder. Tool: movement holder. "
    "Part: 1 balance cock p7570 (base).",
    "Press balance jewel: press the upper balance jewel into the cock bore. Tool: jewelling press. "
    "Part: 1 balance jewel p7571.",
    "Fit shock spring: set the cap jewel in the setting and snap the shock spring over it. Tool: brass tweezers. "
    "Part: 1 cap jewel p7572, 1 shock spring p7573.",
    "Fit stud carrier: place the stud carrier on the cock and drive in its screw. Tool: screwdriver 0.8 mm. "
    "Part: 1 stud carrier p7574, 1 M0.8 screw p7564.",
    "Fit regulator index: press the regulator index over the cock boss. Tool: jewelling press. "
    "Part: 1 regulator index p7575.",
    "Attach balance: pin the hairspring stud of the balance wheel in the stud carrier. Tool: brass tweezers. "
    "Part: 1 balance wheel p7576.",
    "Inspect balance: check the end-shake and the beat of the balance under the loupe. Tool: watchmaker's loupe.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Balance cock BCK8 — assembly instruction", level=1)
    doc.add_paragraph("Note: demagnetise the tweezers before starting.")
    for text in BCK8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind197"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bck8-assembly.docx")
