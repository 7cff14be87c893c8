"""Generate the Word document of the blind620 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/zpf2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (wpf6) and the numbered plain-text instruction (bwk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ZPF2_PARAS = [
    "Mount sole plate: clamp the sole plate in the foot fixture. Tool: foot fixture. "
    "Part: 1 sole plate p15687 (base).",
    "Rivet slide bar: rivet the slide bar onto the back of the sole plate. Tool: rivet press. "
    "Part: 1 slide bar p15688. After: 1.",
    "Insert guide pin: press the guide pin into the sole plate bore. Tool: arbor press. "
    "Part: 1 guide pin p15689. After: 1.",
    "Fit slide carrier: slide the carrier onto the slide bar so that it rides on the guide pin. Tool: micro tweezers. "
    "Part: 1 slide carrier p15690. After: 2, 3.",
    "Drive lock screw: turn the knurled lock screw into the carrier until it clamps the bar. Tool: screwdriver. "
    "Part: 1 knurled lock screw p15691. After: 4.",
    "Clip shank adapter: clip the snap-on shank adapter onto the slide carrier. Tool: foot fixture. "
    "Part: 1 shank adapter p15686. After: 5.",
    "Slide check: move the carrier from the left to the right stop on the test plate. Tool: test plate. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Zipper presser foot ZPF2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the sole plates free of oil before riveting.")
    for text in ZPF2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind620"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "zpf2-assembly.docx")
