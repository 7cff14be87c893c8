"""Generate the Word document of the blind265 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ttc5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times and no
predecessors: the steps run in document order). The Markdown table (gsx6) and the CSV routing sheet (sym3)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TTC5_PARAS = [
    "Mount cartridge housing: set the cartridge housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 cartridge housing p5553 (base).",
    "Insert compression spring: compress the spring and drop it into the housing. Tool: spring compressor. "
    "Part: 1 compression spring p5554.",
    "Fit thrust washers: lay both thrust washers on the spring seat. Tool: washer tweezers. "
    "Part: 2 thrust washers p5556.",
    "Thread adjuster screw: turn the adjuster screw through the washers into the spring seat. Tool: hex key. "
    "Part: 1 adjuster screw p5555.",
    "Close cartridge cover: put the cover on and drive in the two screws. Tool: torque driver. "
    "Part: 1 cartridge cover p5557, 2 M8 screws p5548.",
    "Turning torque check: turn the adjuster through its range and read the torque. Tool: torque gauge.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tilt tension cartridge TTC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the spring seat before the spring goes in.")
    for text in TTC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind265"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ttc5-assembly.docx")
