"""Generate the Word document of the blind233 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pfh2-assembly.docx (python-docx, heading, note line, numbered paragraphs, no times, no
predecessors: document order). The Markdown table (dta5) and the numbered text (opv9) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PFH2_PARAS = [
    "Clamp portafilter body: clamp the chromed portafilter body in the handle fixture. Tool: handle fixture. "
    "Part: 1 portafilter body p1553 (base).",
    "Fit spout gasket: seat the spout gasket in the spout bore. Tool: O-ring pick. Part: 1 spout gasket p1554.",
    "Screw double spout: screw the double spout into the bore over the gasket. Tool: spout wrench. "
    "Part: 1 double spout p1555.",
    "Insert basket spring: snap the basket retaining spring into the groove of the body. Tool: circlip pliers. "
    "Part: 1 basket spring p1556.",
    "Mount wooden handle: push the wooden handle onto the tang and fix it with the two screws. Tool: torque driver. "
    "Part: 1 wooden handle p1557, 2 M3 screws p1545.",
    "Insert filter basket: press the double filter basket into the body past the spring. Tool: basket press. "
    "Part: 1 filter basket p1558.",
    "Final inspection: check the handle for play and the spout for alignment. Tool: inspection gauge.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Portafilter handle PFH2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the chromed body.")
    for text in PFH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind233"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "pfh2-assembly.docx")
