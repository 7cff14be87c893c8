"""Generate the Word document of the blind512 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gap2-assembly.docx (python-docx, heading, a note line and numbered paragraphs, no times).
The Markdown table (dsg5), the CSV routing sheet (lkc9) and the numbered text (pac8) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GAP2_PARAS = [
    "Place pad base: set the pad base in the pad fixture. Tool: pad fixture. "
    "Part: 1 pad base p13891 (base).",
    "Lay gel insert: lay the gel insert into the pocket of the pad base. Tool: pad fixture. "
    "Part: 1 gel insert p13892. After: 1.",
    "Press threaded inserts: press the four threaded inserts into the underside of the base. Tool: insert press. "
    "Part: 4 threaded inserts p13893. After: 1.",
    "Stretch cover: stretch the PU cover over the gel insert and the base. Tool: cover stretcher. "
    "Part: 1 PU cover p13894. After: 2, 3.",
    "Staple cover edge: staple the cover edge to the underside of the base. Tool: pneumatic stapler. "
    "Part: 12 staples p13895. After: 4.",
    "Visual inspection: check the cover for wrinkles and the inserts for position. Tool: inspection lamp. "
    "After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Gel armrest pad GAP2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the gel inserts away from the stapler air exhaust.")
    for text in GAP2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind512"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "gap2-assembly.docx")
