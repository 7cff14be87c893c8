"""Generate the Word document of the blind511 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tmm2-assembly.docx (python-docx, heading, a note and numbered paragraphs; no times and no
After fields, so the steps follow in document order). The Markdown table (vph3), the CSV routing sheet
(dmm5) and the numbered text (cph6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TMM2_PARAS = [
    "Clamp tilt bracket: clamp the tilt bracket in the bench vise. Tool: bench vise. "
    "Part: 1 tilt bracket p13871 (base).",
    "Insert pivot bushings: press the two pivot bushings into the bracket ears. Tool: bushing press. "
    "Part: 2 pivot bushings p13872.",
    "Mount tilt servo: set the tilt servo in its pocket and fix it with two M3 screws. Tool: torque driver. "
    "Part: 1 tilt servo p13873, 2 M3 screws p13879.",
    "Fit motor cradle: hold the motor cradle between the bushings and drive the pivot pin through. "
    "Tool: pin punch. Part: 1 motor cradle p13874, 1 pivot pin p13875.",
    "Connect servo horn: link the servo horn to the cradle arm and tighten the grub screw. Tool: hex key.",
    "Sweep test: drive the servo through the full tilt range and check the cradle for binding. Tool: servo tester.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tilt motor mount TMM2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check that the servo is centred before you start.")
    for text in TMM2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind511"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tmm2-assembly.docx")
