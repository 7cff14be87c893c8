"""Generate the Word document of the blind238 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rdp4-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (lmp7) and the numbered plain-text instruction (spc2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RDP4_PARAS = [
    "Mount barrel body: clamp the barrel body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 barrel body p1890 (base).",
    "Insert ratchet rack: slide the ratchet rack into the barrel body. Tool: rack guide. "
    "Part: 1 ratchet rack p1891. After: 1.",
    "Fit step dial: set the step dial on the body top and secure it with the retaining ring. Tool: circlip pliers. "
    "Part: 1 step dial p1892, 1 retaining ring p1893. After: 1.",
    "Install thumb lever: hook the thumb lever onto the ratchet rack and drive the lever pin through. "
    "Tool: pin punch. Part: 1 thumb lever p1894, 1 lever pin p1895. After: 2, 3.",
    "Press adapter O-ring: press the O-ring into the groove of the tip adapter. Tool: seal press. "
    "Part: 1 adapter O-ring p1896. After: 4.",
    "Screw on tip adapter: screw the tip adapter onto the barrel nose and fix it with two M2 screws. "
    "Tool: torque driver. Part: 1 tip adapter p1897, 2 M2 screws p1882. After: 5.",
    "Dispense check: fit a syringe tip, dispense ten steps onto the balance and check each step volume. "
    "Tool: calibration balance. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Repeater pipette RDP4 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the ratchet rack lightly before assembly.")
    for text in RDP4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind238"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rdp4-assembly.docx")
