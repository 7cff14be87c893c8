"""Generate the Word document of the blind134 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clt2-assembly.docx (python-docx: heading, a note and numbered paragraphs, no times,
no predecessors, so the steps follow document order). The Markdown table (fhp4) and the numbered
plain-text document (wfp8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLT2_PARAS = [
    "Clamp latch plate: clamp the stainless latch plate in the latch fixture. Tool: latch fixture. "
    "Part: 1 latch plate p1280 (base).",
    "Insert torsion spring: hook the torsion spring over the spring post. Tool: spring hook. "
    "Part: 1 torsion spring p1281.",
    "Fit latch bolt: slide the latch bolt through both guides against the spring. Tool: latch fixture. "
    "Part: 1 latch bolt p1282.",
    "Rivet hinge pin: set the hinge pin and close it with two rivets. Tool: rivet gun. "
    "Part: 1 hinge pin p1283, 2 rivets p1284.",
    "Screw on thumb handle: fasten the thumb handle to the bolt with two screws. Tool: electric screwdriver. "
    "Part: 1 thumb handle p1285, 2 M3 screws p1252.",
    "Function check: open and close the latch twenty times and gauge the bolt throw. Tool: go/no-go gauge.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cage latch CLT2 — assembly instruction", level=1)
    doc.add_paragraph("Note: deburr the latch plate edges before the first step.")
    for text in CLT2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind134"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "clt2-assembly.docx")
