"""Generate the Word document of the blind165 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/icd2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (phc4) and the CSV routing sheet (lrh8, no precedence column: document order)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ICD2_PARAS = [
    "Mount dock housing: clamp the dock housing in the dock fixture. Tool: dock fixture. "
    "Part: 1 dock housing p9893 (base).",
    "Insert contact pins: press the four contact pins into the contact block. Tool: pin press. "
    "Part: 4 contact pins p9894. After: 1.",
    "Fit latch lever: hook the latch spring on the latch lever and set both into the housing. Tool: spring hook. "
    "Part: 1 latch lever p9895, 1 latch spring p9896. After: 1.",
    "Mount contact board: lay the contact board over the pins and fix it with two screws. Tool: torque driver. "
    "Part: 1 contact board p9897, 2 M2 screws p9883. After: 2.",
    "Fit ink seal: press the rubber ink seal into the needle port. Tool: seal press. "
    "Part: 1 ink seal p9898. After: 3, 4.",
    "Snap dock cover: put the dock cover on and snap it closed. Tool: snap fixture. "
    "Part: 1 dock cover p9899. After: 5.",
    "Contact test: insert a test cartridge and check continuity on all four pins. Tool: continuity tester. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ink cartridge dock ICD2 — assembly instruction", level=1)
    doc.add_paragraph("Note: do not touch the contact pins with bare fingers.")
    for text in ICD2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind165"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "icd2-assembly.docx")
