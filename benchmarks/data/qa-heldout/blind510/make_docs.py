"""Generate the Word document of the blind510 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fhs9-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (wbl3) and the numbered plain-text instruction (wlk8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FHS9_PARAS = [
    "Clamp hanger tube: clamp the hanger tube in the hanger fixture, swivel end up. Tool: hanger fixture. "
    "Part: 1 hanger tube p13850 (base).",
    "Press swivel bushings: press the two swivel bushings into the top end of the tube. Tool: arbor press. "
    "Part: 2 swivel bushings p13851. After: 1.",
    "Rivet footplate bracket: rivet the footplate bracket to the lower end of the tube. Tool: rivet press. "
    "Part: 1 footplate bracket p13852, 2 rivets p13846. After: 1.",
    "Insert swing pin: push the swing pin through the bushings and fit the release latch on it. Tool: pin punch. "
    "Part: 1 swing pin p13853, 1 release latch p13854. After: 2.",
    "Mount footplate: set the footplate on the bracket and tighten the two screws. Tool: torque wrench. "
    "Part: 1 footplate p13855, 2 M5 screws p13848. After: 3, 4.",
    "Fit heel loop: clip the heel loop onto the back edge of the footplate. Tool: clip pliers. "
    "Part: 1 heel loop p13856. After: 5.",
    "Swing test: swing the hanger out and back ten times and check that the release latch holds. "
    "Tool: swing test jig. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Swing-away footrest hanger FHS9 — assembly instruction", level=1)
    doc.add_paragraph("Note: left and right hangers are built the same way.")
    for text in FHS9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind510"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fhs9-assembly.docx")
