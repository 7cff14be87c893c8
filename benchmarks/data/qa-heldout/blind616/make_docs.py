"""Generate the Word document of the blind616 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sdl2-assembly.docx (python-docx: heading, a note, numbered paragraphs with times in minutes and
After lines). The Markdown routing (ckb4) and the plain-text instruction (lhl6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SDL2_PARAS = [
    "Load lid shell: place the lid shell in the lid fixture, inside up. Tool: lid fixture. "
    "Part: 1 lid shell p15628 (base). Time: 0.5 min.",
    "Press hinge pins: press both hinge pins into the lugs of the lid shell. Tool: arbor press. "
    "Part: 2 hinge pins p15629. Time: 1 min. After: 1.",
    "Insert bellows seal: push the silicone bellows seal into the lid groove. Tool: seal roller. "
    "Part: 1 bellows seal p15630. Time: 2 min. After: 1.",
    "Mount bellows cap: snap the bellows cap onto the seal. Tool: lid fixture. "
    "Part: 1 bellows cap p15631. Time: 1 min. After: 3.",
    "Fit hinge bracket: set the hinge bracket on the pins and drive in the two screws. Tool: torque driver. "
    "Part: 1 hinge bracket p15632, 2 M3 screws p15627. Time: 1.5 min. After: 2, 4.",
    "Leak test: blow air through the bellows and check the seal for leaks. Tool: leak tester. "
    "Time: 2 min. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Single-dose hopper lid SDL2 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the bellows seal with clean gloves only.")
    for text in SDL2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind616"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sdl2-assembly.docx")
