"""Generate the Word document of the blind519 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lkr5-assembly.docx (python-docx: heading, a note, numbered List Number paragraphs, no times).
The Markdown table (sld3), the CSV routing sheet (unf7) and the numbered plain text (utp4) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LKR5_PARAS = [
    "Load lid body: set the lid body in the lid nest, dome side down. Tool: lid nest. "
    "Part: 1 lid body p14012 (base).",
    "Press lid O-ring: press the lid O-ring into the groove under the lid rim. Tool: O-ring press. "
    "Part: 1 lid O-ring p14001. After: 1.",
    "Fit lock ring: lay the lock ring over the lid body and turn it onto the bayonet lugs. "
    "Tool: lock ring spanner. Part: 1 lock ring p14013. After: 2.",
    "Insert gauge port plug: screw the gauge port plug into the threaded port of the lid. "
    "Tool: torque wrench. Part: 1 gauge port plug p14014. After: 1.",
    "Mount retaining clips: clip the three retaining clips onto the lock ring. Tool: clip pliers. "
    "Part: 3 retaining clips p14015. After: 3, 4.",
    "Check clip engagement: pull each retaining clip and check that it holds. Tool: pull gauge. "
    "Part: 1 inspection tag p14019. After: 5.",
    "Leak test: seal the lid on the test pot and watch the pressure drop. Tool: leak test rig. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Lock-ring strainer lid LKR5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the O-rings off the bench top; lubricate with silicone grease only.")
    for text in LKR5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind519"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lkr5-assembly.docx")
