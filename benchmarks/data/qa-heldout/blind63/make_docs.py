"""Generate the Word document of the blind63 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cgb2-assembly.docx (python-docx, heading, a note and numbered paragraphs with After
references, no times). The Markdown table (smg4) and the numbered plain text (bjb7) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CGB2_PARAS = [
    "Clamp burr carrier: clamp the burr carrier in the burr fixture, drive side down. Tool: burr fixture. "
    "Part: 1 burr carrier p6220 (base).",
    "Press carrier bearing: press the carrier bearing into the carrier hub. Tool: arbor press. "
    "Part: 1 carrier bearing p6221. After: 1.",
    "Fit conical burr: place the conical burr on the drive shaft and turn it until it keys. Tool: burr wrench. "
    "Part: 1 conical burr p6222. After: 2.",
    "Mount ring burr: set the ring burr into the adjustment collar. Tool: burr wrench. "
    "Part: 1 ring burr p6223, 1 adjustment collar p6224. After: 1.",
    "Lubricate adjustment thread: grease the thread of the adjustment collar. Tool: grease dispenser. "
    "Part: 1 food-grade grease p6206. After: 4.",
    "Join burr halves: screw the collar onto the carrier and fix it with the three screws. Tool: torque driver. "
    "Part: 3 M4 screws p6208. After: 3, 5.",
    "Set grind gap: turn the collar until the feeler gauge just slides between the burrs. Tool: feeler gauge. "
    "After: 6.",
    "Grind test: grind a test dose of beans and check the particle size. Tool: grind test rig. After: 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Coffee grinder burr set CGB2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the burr edges away from metal tools; handle burrs by their faces only.")
    for text in CGB2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind63"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cgb2-assembly.docx")
