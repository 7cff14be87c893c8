"""Generate the Word document of the blind243 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hop5-assembly.docx (python-docx, heading, a Note paragraph and numbered paragraphs, no times).
The Markdown table (cbs8), the CSV routing sheet (fbs3) and the numbered text (hdg6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HOP5_PARAS = [
    "Clamp hopper body: clamp the hopper body in the hopper fixture, throat down. Tool: hopper fixture. "
    "Part: 1 hopper body p2091 (base).",
    "Fit shutter slide: snap the shutter slide into the throat guides. Tool: snap tool. "
    "Part: 1 shutter slide p2092. After: 1.",
    "Insert throat seal: press the seal ring into the hopper throat. Tool: seal press. "
    "Part: 1 seal ring p2093. After: 2.",
    "Attach lid hinge: tap the two hinge pins into the hinge lugs. Tool: pin punch. "
    "Part: 2 hinge pins p2094. After: 1.",
    "Fit hopper lid: snap the hopper lid onto the hinge pins. Tool: snap tool. "
    "Part: 1 hopper lid p2095. After: 3, 4.",
    "Apply capacity label: stick the capacity label on the front face. Tool: label applicator. "
    "Part: 1 capacity label p2096. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bean hopper HOP5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear clean gloves; the hopper is a food-contact part.")
    for text in HOP5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind243"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hop5-assembly.docx")
