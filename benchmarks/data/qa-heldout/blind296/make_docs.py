"""Generate the Word document of the blind296 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/csh3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: the steps follow document order). The Markdown table (xbt4) and the numbered
plain-text instruction (blk7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CSH3_PARAS = [
    "Clamp holder plate: clamp the cassette holder plate in the tray fixture. Tool: tray fixture. "
    "Part: 1 holder plate p10293 (base).",
    "Press guide rollers: press the four guide rollers into the plate corners. Tool: arbor press. "
    "Part: 4 guide rollers p10294.",
    "Hook clamp springs: hook the two clamp springs between the plate and the sliding clamp. Tool: spring hook. "
    "Part: 2 clamp springs p10283.",
    "Mount size sensor: fasten the cassette size sensor under the plate with the two screws. Tool: torque driver. "
    "Part: 1 cassette size sensor p10295, 2 M4 screws p10285.",
    "Route sensor cable: plug the sensor cable into the sensor and clip it along the plate edge. "
    "Tool: cable clip pliers. Part: 1 sensor cable p10296.",
    "Apply rating label: stick the rating label on the underside of the plate. Tool: label applicator. "
    "Part: 1 rating label p10297.",
    "Cassette fit check: insert the test cassette and check that the size sensor reports the right format. "
    "Tool: test cassette.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cassette holder CSH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the size sensor by its edges only.")
    for text in CSH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind296"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "csh3-assembly.docx")
