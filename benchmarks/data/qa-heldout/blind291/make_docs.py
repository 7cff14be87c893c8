"""Generate the Word document of the blind291 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cgr6-assembly.docx (python-docx, heading, a note and numbered paragraphs, times in seconds,
predecessors given). The Markdown table (bru4) and the numbered plain text (hpr5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CGR6_PARAS = [
    "Load grinder body: clamp the grinder body in the grinder fixture, motor side down. Tool: grinder fixture. "
    "Part: 1 grinder body p10207 (base). Time: 25 s.",
    "Press motor bearing: press the ball bearing into the motor seat of the body. Tool: bearing press. "
    "Part: 1 ball bearing p10208. Time: 35 s. After: 1.",
    "Insert burr carrier: push the burr carrier with the conical burr onto the drive shaft. Tool: carrier tool. "
    "Part: 1 burr carrier p10209, 1 conical burr p10210. Time: 55 s. After: 2.",
    "Fit ring burr: set the ring burr in the upper housing and check it sits flat. Tool: burr gauge. "
    "Part: 1 ring burr p10211. Time: 40 s. After: 1.",
    "Fix adjustment ring: screw the adjustment ring over the ring burr and drive in the three screws. "
    "Tool: torque driver. Part: 1 adjustment ring p10212, 3 M3 screws p10205. Time: 45 s. After: 3, 4.",
    "Calibrate grind: set the zero point of the burrs and check the gap. Tool: burr gauge. "
    "Time: 60 s. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Conical burr grinder CGR6 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the burrs by their edges only.")
    for text in CGR6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind291"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cgr6-assembly.docx")
