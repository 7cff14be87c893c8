"""Generate the Word document of the blind262 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/csh26-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: steps follow document order). The Markdown table (mgr26) and the CSV routing
sheet (lca62) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CSH26_PARAS = [
    "Clamp sheave bracket: clamp the sheave bracket in the mast fixture. Tool: mast fixture. "
    "Part: 1 sheave bracket p5276 (base).",
    "Press sheave bearing: press the sealed bearing into the hub of the chain sheave. Tool: roller press. "
    "Part: 1 chain sheave p5277, 1 sealed bearing p5262.",
    "Insert sheave axle: push the sheave axle through the bracket and the sheave. Tool: pin press. "
    "Part: 1 sheave axle p5278.",
    "Fit snap rings: set a snap ring in the groove at each end of the axle. Tool: snap ring pliers. "
    "Part: 2 snap rings p5279.",
    "Mount chain guard: put the chain guard over the sheave and drive in the four guard screws. "
    "Tool: torque wrench. Part: 1 chain guard p5267, 4 guard screws p5268.",
    "Grease sheave: fill the sheave bearing with grease through the axle bore. Tool: grease gun.",
    "Rotation check: turn the sheave and measure its runout. Tool: dial indicator.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Chain sheave head CSH26 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the chain guard.")
    for text in CSH26_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind262"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "csh26-assembly.docx")
