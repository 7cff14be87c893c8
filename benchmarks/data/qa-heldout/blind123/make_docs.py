"""Generate the Word document of the blind123 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hcx7-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (rsh4) and the numbered plain-text steps (pde8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HCX7_PARAS = [
    "Clamp coupler body: clamp the coupler body in the soft-jaw vise. Tool: soft-jaw vise. "
    "Part: 1 coupler body p1430 (base).",
    "Insert O-ring: roll the O-ring into the inner groove of the body. Tool: O-ring pick. "
    "Part: 1 O-ring p1431. After: 1.",
    "Fit locking balls: drop the four locking balls into the ball holes. Tool: magnetic pen. "
    "Part: 4 locking balls p1432. After: 1.",
    "Slide release sleeve: slide the sleeve spring and the release sleeve over the balls. Tool: sleeve press. "
    "Part: 1 release sleeve p1433, 1 sleeve spring p1434. After: 3.",
    "Insert filter screen: press the filter screen into the hose end of the body. Tool: seal press. "
    "Part: 1 filter screen p1422. After: 2.",
    "Fasten hose tail: screw on the hose tail and drive in the two retaining screws. Tool: torque driver. "
    "Part: 1 hose tail p1435, 2 stainless screws p1416. After: 4, 5.",
    "Leak test: pressurise the coupler to 6 bar and check for leaks. Tool: leak tester. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hose quick coupler HCX7 — assembly instruction", level=1)
    doc.add_paragraph("Note: lubricate O-rings with silicone grease only.")
    for text in HCX7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind123"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hcx7-assembly.docx")
