"""Generate the Word document of the blind70 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lcb2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: steps follow document order). The Markdown table (dis6), the CSV routing sheet
(thc3) and the numbered plain-text instruction (rps9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LCB2_PARAS = [
    "Clamp bracket profile: clamp the aluminium bracket profile in the bench vise. Tool: bench vise. "
    "Part: 1 bracket profile p6741 (base).",
    "Drill mounting holes: drill the two mounting holes at the marked positions. Tool: pillar drill.",
    "Deburr holes: deburr both mounting holes. Tool: deburring tool.",
    "Insert slot nuts: slide the slot nuts into the T-slot of the profile. Tool: hex key. "
    "Part: 4 slot nuts p6742.",
    "Fit swivel mount: set the swivel mount on the slot nuts and tighten the four screws. Tool: torque driver. "
    "Part: 1 swivel mount p6743, 4 M4 screws p6705.",
    "Attach damping pads: stick the rubber damping pads on the back of the mount. Tool: pressure roller. "
    "Part: 2 damping pads p6744.",
    "Check alignment: check that the bracket is square with the laser alignment tool. Tool: laser alignment tool.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Light curtain bracket LCB2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses while drilling.")
    for text in LCB2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind70"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lcb2-assembly.docx")
