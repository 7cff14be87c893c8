"""Generate the Word document of the blind81 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/thc4-assembly.docx (python-docx, heading and numbered paragraphs, times in seconds).
The Markdown table (lhb2) and the numbered plain text (fhd3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

THC4_PARAS = [
    "Mount clamp body: set the clamp body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 clamp body p7411 (base). Time: 25 s.",
    "Press guide pins: press both jaw guide pins into the clamp body. Tool: arbor press. "
    "Part: 2 guide pins p7412. Time: 35 s. After: 1.",
    "Fit sliding jaw: slide the jaw onto the guide pins. Tool: assembly fixture. "
    "Part: 1 sliding jaw p7413. Time: 30 s. After: 2.",
    "Insert clamp spindle: thread the spindle through the body and screw the knob onto it. Tool: knob wrench. "
    "Part: 1 clamp spindle p7414, 1 clamp knob p7415. Time: 50 s. After: 1.",
    "Drive safety pin: drive the safety pin through the jaw stop. Tool: pin punch. "
    "Part: 1 safety pin p7416. Time: 20 s. After: 3, 4.",
    "Screw bubble level: fit the bubble level on top and drive in both screws. Tool: torque driver. "
    "Part: 1 bubble level p7417, 2 M2 screws p7440. Time: 40 s. After: 5.",
    "Clamp test: clamp a test plate and measure the holding force. Tool: force gauge. Time: 60 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tripod head clamp THC4 — assembly instruction", level=1)
    for text in THC4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind81"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "thc4-assembly.docx")
