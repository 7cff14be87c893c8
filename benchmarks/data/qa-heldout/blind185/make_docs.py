"""Generate the Word document of the blind185 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wnp8-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times,
branch after step 1, join at step 5). The Markdown table (krb3) and the numbered plain text (cph9)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WNP8_PARAS = [
    "Mount post tube: clamp the square post tube upright in the post fixture. Tool: post fixture. "
    "Part: 1 post tube p6680 (base).",
    "Press bow stop bushing: press the bow stop bushing into the cross bore of the post. Tool: arbor press. "
    "Part: 1 bow stop bushing p6681. After: 1.",
    "Fit winch plate: set the winch plate on the post head and tighten the four bolts. Tool: torque wrench. "
    "Part: 1 winch plate p6682, 4 M10 hex bolts p6690. After: 1.",
    "Attach bow roller: slide the bow roller onto the roller axle and tap the axle into the bushing. "
    "Tool: rubber mallet. Part: 1 bow roller p6683, 1 roller axle p6684. After: 2.",
    "Tighten U-bolts: put the two U-bolts around the drawbar and tighten the nuts crosswise. "
    "Tool: torque wrench. Part: 2 U-bolts p6685, 4 nyloc nuts p6686. After: 3, 4.",
    "Final inspection: check every fastener and set a torque mark on each nut. Tool: marker pen. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Winch post WNP8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the galvanised post tube.")
    for text in WNP8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind185"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "wnp8-assembly.docx")
