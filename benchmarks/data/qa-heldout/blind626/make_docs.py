"""Generate the Word document of the blind626 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lkg7-assembly.docx (python-docx, a heading, a note and numbered paragraphs, no times).
The Markdown table (tgs5), the CSV routing sheet (slb3) and the numbered text (slr4) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LKG7_PARAS = [
    "Mount gear housing: clamp the gear housing in the housing fixture. Tool: housing fixture. "
    "Part: 1 gear housing p15794 (base).",
    "Insert worm shaft: slide the worm shaft into the side bore of the gear housing. Tool: shaft guide. "
    "Part: 1 worm shaft p15781. After: 1.",
    "Press gear wheel: press the gear wheel onto the hollow post. Tool: gear press. "
    "Part: 1 gear wheel p15795, 1 hollow post p15796. After: 1.",
    "Insert locking pin: push the locking pin down the hollow post. Tool: pin pusher. "
    "Part: 1 locking pin p15797. After: 3.",
    "Close housing: fit the cover plate and drive in the two screws. Tool: torque driver. "
    "Part: 1 cover plate p15787, 2 M2 screws p15785. After: 2, 4.",
    "Fit thumbwheel: screw the locking thumbwheel onto the bottom of the post. Tool: thumbwheel key. "
    "Part: 1 locking thumbwheel p15798. After: 5.",
    "Lock test: thread a test string, turn the thumbwheel and check that the pin clamps the string. "
    "Tool: string tension gauge. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Locking tuner gear LKG7 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep grease off the locking pin.")
    for text in LKG7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind626"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lkg7-assembly.docx")
