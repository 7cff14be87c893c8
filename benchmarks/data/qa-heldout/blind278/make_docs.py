"""Generate the Word document of the blind278 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/edc2-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (mdc6) and the numbered plain-text instruction (rhk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EDC2_PARAS = [
    "Mount end clamp body: clamp the end clamp body in the clamp fixture. Tool: clamp fixture. "
    "Part: 1 end clamp body p9087 (base).",
    "Insert hex bolt: push the M8 hex bolt through the slot of the body. Tool: bolt feeder. "
    "Part: 1 M8 hex bolt p9081. After: 1.",
    "Fit end stop: snap the plastic end stop onto the clamp foot. Tool: snap fixture. "
    "Part: 1 end stop p9088. After: 1.",
    "Fit retaining spring: slip the retaining spring over the bolt shank. Tool: spring hook. "
    "Part: 1 retaining spring p9082. After: 2, 3.",
    "Thread T-nut: screw the T-nut onto the bolt end by two turns. Tool: torque driver. "
    "Part: 1 T-nut p9084. After: 4.",
    "Attach size label: stick the frame-height label on the side of the body. Tool: label printer. "
    "Part: 1 size label p9089. After: 5.",
    "Visual inspection: check the end stop and the spring seat under the inspection lamp. Tool: inspection lamp. "
    "After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("PV module end clamp EDC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the anodised surfaces free of scratches.")
    for text in EDC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind278"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "edc2-assembly.docx")
