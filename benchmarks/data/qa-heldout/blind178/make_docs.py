"""Generate the Word document of the blind178 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/saj5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (cpc4) and the numbered plain-text instruction (wsp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SAJ5_PARAS = [
    "Mount seat rail: clamp the seat rail in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 seat rail p6189 (base).",
    "Insert slider block: push the slider block onto the rail. Tool: rubber mallet. "
    "Part: 1 slider block p6190. After: 1.",
    "Fit pop pin housing: bolt the pop pin housing to the slider block. Tool: torque wrench. "
    "Part: 1 pop pin housing p6191, 2 M8 hex bolts p6184. After: 2.",
    "Install detent spring: drop the detent spring into the pop pin housing. Tool: spring pliers. "
    "Part: 1 detent spring p6192. After: 3.",
    "Press end caps: press the two end caps onto the rail ends. Tool: bearing press. "
    "Part: 2 end caps p6193. After: 1.",
    "Screw in adjuster knob: thread the adjuster knob into the housing over the spring. Tool: hex key. "
    "Part: 1 adjuster knob p6194. After: 4, 5.",
    "Function check: slide the seat through every hole position and check that the pin engages. "
    "Tool: go/no-go gauge. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Seat adjuster SAJ5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the rail.")
    for text in SAJ5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind178"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "saj5-assembly.docx")
