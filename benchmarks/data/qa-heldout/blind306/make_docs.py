"""Generate the Word document of the blind306 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cab7-assembly.docx (python-docx: heading, a note, numbered paragraphs, no times, no
predecessors, so the steps follow document order). The Markdown table (fmr8), the CSV routing
sheet (lca5) and the prose text (mrs3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CAB7_PARAS = [
    "Clamp anchor bolt: clamp the anchor bolt in the bench vice, thread up. Tool: bench vice. "
    "Part: 1 anchor bolt p10455 (base).",
    "Thread chain clevis: screw the chain clevis onto the bolt thread until it bottoms. Tool: clevis spanner. "
    "Part: 1 chain clevis p10456.",
    "Insert clevis pin: press the clevis pin through the clevis and the chain end link. Tool: pin press. "
    "Part: 1 clevis pin p10457.",
    "Fit spring washers: slide the two spring washers over the bolt thread. Tool: washer tongs. "
    "Part: 2 spring washers p10458.",
    "Tighten lock nuts: run the two lock nuts down against the washers and torque them. Tool: torque wrench. "
    "Part: 2 lock nuts p10454.",
    "Paint lock mark: paint a line across nut and thread. Tool: paint marker.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Chain anchor bolt CAB7 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the chain.")
    for text in CAB7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind306"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cab7-assembly.docx")
