"""Generate the Word document of the blind261 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tkb8-assembly.docx (python-docx: heading, a note, List Number paragraphs, no times and no
predecessors, so the steps follow document order). The Markdown table (kpb3) and the numbered
plain-text instruction (fkl6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TKB8_PARAS = [
    "Load base plate: place the base plate in the base fixture. Tool: base fixture. "
    "Part: 1 base plate p5148 (base).",
    "Fit power connector: press the power connector into the centre of the base plate. Tool: connector press. "
    "Part: 1 power connector p5141.",
    "Solder thermal fuse: solder the thermal fuse into the live line of the connector. Tool: soldering iron. "
    "Part: 1 thermal fuse p5149.",
    "Fit base cover: put the base cover on and drive in the three screws. Tool: torque driver. "
    "Part: 1 base cover p5159, 3 self-tapping screws p5146.",
    "Continuity test: check continuity between the connector pins and the fuse. Tool: multimeter.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Travel kettle base TKB8 — assembly instruction", level=1)
    doc.add_paragraph("Note: disconnect the soldering station when leaving the bench.")
    for text in TKB8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind261"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tkb8-assembly.docx")
