"""Generate the Word document of the blind142 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/plv2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no After:
the steps are in document order). The Markdown table (rhd4) and the numbered text (awj8) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PLV2_PARAS = [
    "Clamp fixed handle: clamp the fixed handle in the pliers fixture. Tool: pliers fixture. "
    "Part: 1 fixed handle p4970 (base).",
    "Position upper jaw: line the upper jaw up with the pivot bore of the fixed handle. Tool: pliers fixture. "
    "Part: 1 upper jaw p4971.",
    "Press pivot rivet: press the pivot rivet through the jaw and the handle. Tool: arbor press. "
    "Part: 1 pivot rivet p4972.",
    "Lubricate pivot: put one grease dose on the pivot rivet. Tool: grease gun. Part: 1 grease dose p4952.",
    "Hook release spring: hook the release spring between the jaw and the handle. Tool: spring hook. "
    "Part: 1 release spring p4973.",
    "Insert adjusting screw: turn the adjusting screw into the end of the fixed handle. Tool: torque driver. "
    "Part: 1 adjusting screw p4974.",
    "Mount release lever: fit the release lever on the movable handle and set the two lever rivets. "
    "Tool: arbor press. Part: 1 release lever p4975, 2 lever rivets p4976.",
    "Locking test: clamp the test bar and check that the pliers lock and release. Tool: test bar.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Locking pliers pivot PLV2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves at this station.")
    for text in PLV2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind142"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "plv2-assembly.docx")
