"""Generate the Word document of the blind106 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tmr2-assembly.docx (python-docx: a heading, a note and Word-numbered paragraphs,
no times, no predecessors, so the steps follow document order). The Markdown table (dcl4) and
the numbered plain-text instruction (rwh8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TMR2_PARAS = [
    "Clamp roller tube: clamp the steel roller tube in the roller fixture. Tool: roller fixture. "
    "Part: 1 roller tube p9541 (base).",
    "Press left end plug: press the left end plug into the tube until it bottoms. Tool: arbor press. "
    "Part: 1 left end plug p9542.",
    "Insert axle: slide the roller axle through the left end plug and the tube. Tool: roller fixture. "
    "Part: 1 roller axle p9543.",
    "Press right end plug: press the right end plug over the axle into the tube. Tool: arbor press. "
    "Part: 1 right end plug p9544.",
    "Press bearings: press one ball bearing onto each axle end. Tool: bearing press. "
    "Part: 2 ball bearings p9545.",
    "Fit retaining rings: snap a retaining ring into the groove at each axle end. Tool: circlip pliers. "
    "Part: 2 retaining rings p9546.",
    "Mount drive pulley: fit the drive pulley on the left axle end and tighten its set screw. Tool: hex key. "
    "Part: 1 drive pulley p9547, 1 set screw p9548.",
    "Balance check: spin the roller on the balancing stand and check the runout. Tool: balancing stand.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Treadmill roller TMR2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the tube.")
    for text in TMR2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind106"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tmr2-assembly.docx")
