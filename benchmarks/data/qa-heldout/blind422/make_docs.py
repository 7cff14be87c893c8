"""Generate the Word document of the blind422 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hcl38-assembly.docx (python-docx: a heading, a note line and Word-numbered step
paragraphs with Tool / Part / After fields, no times). The Markdown table (fhj42), the CSV routing
sheet (flv26) and the prose text (stq61) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HCL38_PARAS = [
    "Mount clamp body: clamp the clamp body in the bench vise with soft jaws. Tool: bench vise. "
    "Part: 1 clamp body p12395 (base).",
    "Ream bar bore: ream the handlebar bore to size. Tool: hand reamer. After: 1.",
    "Insert shim sleeve: slide the shim sleeve into the reamed bore. Tool: rubber mallet. "
    "Part: 1 shim sleeve p12396. After: 2.",
    "Position face plate: set the face plate on the clamp body and line up the bolt holes. "
    "Tool: alignment pins. Part: 1 face plate p12397. After: 1.",
    "Insert clamp bolts: put the four M6 hex bolts through the face plate and start them by hand. "
    "Tool: hex key set. Part: 4 M6 hex bolts p12384. After: 3, 4.",
    "Torque clamp bolts: tighten the four bolts in a cross pattern to the drawing torque. "
    "Tool: torque wrench. After: 5.",
    "Slip test: clamp a test bar and load it to check that the bar does not rotate. "
    "Tool: slip test rig. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Scooter handlebar clamp HCL38 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the bar bore and the shim sleeve free of grease.")
    for text in HCL38_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind422"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hcl38-assembly.docx")
