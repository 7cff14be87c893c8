"""Generate the Word document of the blind153 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/smb3-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (hgv4) and the numbered plain-text instruction (ffd6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SMB3_PARAS = [
    "Mount front board: clamp the front board in the bellows jig. Tool: bellows jig. "
    "Part: 1 front board p9010 (base).",
    "Staple bellows leather: stretch the bellows leather over the board edge and staple it down. "
    "Tool: staple gun. Part: 1 bellows leather p9011, 12 staples p9012. After: 1.",
    "Fit flap valve: press the leather flap valve over the air hole of the front board. Tool: seal press. "
    "Part: 1 flap valve p9013. After: 1.",
    "Attach back board: lay the back board on the free leather edge and staple it down. Tool: staple gun. "
    "Part: 1 back board p9014, 12 staples p9012. After: 2, 3.",
    "Insert bellows spring: set the bellows spring between the two boards. Tool: spring pliers. "
    "Part: 1 bellows spring p9015. After: 4.",
    "Screw bellows to canister: fix the bellows to the smoker canister with two screws. Tool: torque driver. "
    "Part: 1 smoker canister p9016, 2 M5 screws p9004. After: 5.",
    "Puff test: pump the bellows ten times and feel the air at the nozzle. Tool: airflow gauge. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Smoker bellows SMB3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the leather away from the glue station.")
    for text in SMB3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind153"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "smb3-assembly.docx")
