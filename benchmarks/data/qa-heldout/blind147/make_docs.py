"""Generate the Word document of the blind147 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tba8-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (bst2), the CSV routing sheet (flc4) and the numbered text (rgs3) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBA8_PARAS = [
    "Clamp adapter body: hold the glass adapter body in the soft-jaw fixture. Tool: soft-jaw fixture. "
    "Part: 1 adapter body p5383 (base).",
    "Fit O-ring: set the silicone O-ring in the groove of the ground joint. Tool: O-ring pick. "
    "Part: 1 silicone O-ring p5372. After: 1.",
    "Screw hose barb: screw the hose barb onto the adapter thread. Tool: barb wrench. "
    "Part: 1 hose barb p5384. After: 1.",
    "Mount cap nut: put the cap nut over the barb and tighten it. Tool: strap wrench. "
    "Part: 1 cap nut p5385. After: 2, 3.",
    "Slip on hose clamp: push the hose clamp over the barb. Tool: clamp pliers. "
    "Part: 1 hose clamp p5386. After: 4.",
    "Leak test: pressurise the adapter to 0.5 bar and watch the gauge. Tool: leak tester. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tubing adapter TBA8 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the ground joint for chips before you start.")
    for text in TBA8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind147"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tba8-assembly.docx")
