"""Generate the Word document of the blind83 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/krl2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: the steps run in document order). The Markdown table (rcg4) and the numbered text
(sbk6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KRL2_PARAS = [
    "Mount reel frame: place the reel frame in the reel fixture. Tool: reel fixture. "
    "Part: 1 reel frame p7641 (base).",
    "Insert axle: press the steel axle and both ball bearings into the frame bores. Tool: arbor press. "
    "Part: 1 steel axle p7642, 2 ball bearings p7602.",
    "Fit line spool: slide the line spool onto the axle. Tool: spool mandrel. Part: 1 line spool p7643.",
    "Fit ratchet pawl: snap the ratchet pawl and its pawl spring into the frame. Tool: spring hook. "
    "Part: 1 ratchet pawl p7644, 1 pawl spring p7645.",
    "Mount handle grips: push the two handle grips onto the frame arms. Tool: grip mallet. "
    "Part: 2 handle grips p7646.",
    "Wind kite line: wind the kite line onto the spool. Tool: line winder. Part: 1 kite line p7647.",
    "Ratchet check: turn the spool by hand and check that it locks in one direction. Tool: spring scale.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Kite reel KRL2 — assembly instruction", level=1)
    for text in KRL2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind83"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "krl2-assembly.docx")
