"""Generate the Word document of the blind90 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/snb4-assembly.docx (python-docx, a heading and Word-numbered paragraphs, no times).
The Markdown table (dkc6) and the numbered plain-text document (bwr7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SNB4_PARAS = [
    "Mount inner side plate: lay the inner side plate in the block fixture. Tool: block fixture. "
    "Part: 1 inner side plate p8021 (base).",
    "Press sheave bearing: press the needle bearing into the sheave hub. Tool: arbor press. "
    "Part: 1 sheave p8022, 1 needle bearing p8023. After: 1.",
    "Fit swivel shackle: bolt the swivel shackle to the head of the inner side plate. Tool: torque wrench. "
    "Part: 1 swivel shackle p8024, 1 M8 bolt p8005. After: 1.",
    "Insert sheave axle: set the sheave on the plate and push the axle through the bearing. Tool: pin pusher. "
    "Part: 1 sheave axle p8025. After: 2.",
    "Close outer side plate: lay the outer side plate over the sheave and line it up with the axle and shackle bolt. "
    "Tool: block fixture. Part: 1 outer side plate p8026. After: 3, 4.",
    "Rivet axle ends: put a washer on each axle end and peen the ends over. Tool: riveting hammer. "
    "Part: 2 axle washers p8027. After: 5.",
    "Spin test: spin the sheave by hand and check it runs free without side play. Tool: feeler gauge. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Snatch block SNB4 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the needle bearing in its bag until step 2.")
    for text in SNB4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind90"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "snb4-assembly.docx")
