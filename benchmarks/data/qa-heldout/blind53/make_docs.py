"""Generate the Word document of the blind53 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pbk6-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (bsk4), the CSV routing sheet (sdb2) and the plain-text instruction (ecc3) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PBK6_PARAS = [
    "Place cell holder: set the cell holder in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 cell holder p5641 (base).",
    "Insert cells: push the four Li-ion cells into the holder. Tool: cell press. "
    "Part: 4 Li-ion cells p5607. After: 1.",
    "Mount charge board: lay the charge board on the holder pegs. Tool: ESD tweezers. "
    "Part: 1 charge board p5643. After: 1.",
    "Weld nickel strips: spot weld the nickel strips across the cell ends. Tool: spot welder. "
    "Part: 2 nickel strips p5644. After: 2.",
    "Solder board leads: solder the strip leads to the charge board. Tool: soldering iron. After: 3, 4.",
    "Close case: slide the holder into the case, fit the end cap and drive in the two screws. "
    "Tool: electric screwdriver. Part: 1 case p5645, 1 end cap p5646, 2 M3 screws p5603. After: 5.",
    "Charge test: charge and discharge through the USB-C port and check the output voltage. "
    "Tool: battery tester. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Power bank PBK6 — assembly instruction", level=1)
    doc.add_paragraph("Note: never short the cell terminals.")
    for text in PBK6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind53"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "pbk6-assembly.docx")
