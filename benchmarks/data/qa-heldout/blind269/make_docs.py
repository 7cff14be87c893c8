"""Generate the Word document of the blind269 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rsj5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (qdf4), the CSV routing sheet (tpc7) and the numbered text (hef3) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RSJ5_PARAS = [
    "Mount swivel housing: clamp the swivel housing in the housing fixture. Tool: housing fixture. "
    "Part: 1 swivel housing p5876 (base).",
    "Press ball bearings: press both ball bearings into the housing bore. Tool: bearing press. "
    "Part: 2 ball bearings p5877. After: 1.",
    "Press shaft seals: press the two shaft seals into the seal grooves of the housing. Tool: seal press. "
    "Part: 2 shaft seals p5878. After: 1.",
    "Insert rotor shaft: push the rotor shaft through the bearings and seals. Tool: arbor press. "
    "Part: 1 rotor shaft p5879. After: 2, 3.",
    "Fit retaining ring: snap the retaining ring into the shaft groove. Tool: circlip pliers. "
    "Part: 1 retaining ring p5866. After: 4.",
    "Screw dust cap: screw the dust cap onto the side port and tighten it. Tool: torque wrench. "
    "Part: 1 dust cap p5870. After: 5.",
    "Leak test: turn the shaft under pressure and check the seals for leaks. Tool: leak test bench. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rotary swivel joint RSJ5 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the shaft seals lightly before pressing.")
    for text in RSJ5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind269"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rsj5-assembly.docx")
