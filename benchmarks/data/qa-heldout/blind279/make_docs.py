"""Generate the Word document of the blind279 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/spg9-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (hvg7) and the numbered text instruction (gfc2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPG9_PARAS = [
    "Clamp gun body: clamp the suction gun body in the gun body fixture. Tool: gun body fixture. "
    "Part: 1 suction gun body p10014 (base).",
    "Fit fluid needle: slide the fluid needle and the needle spring into the gun body. Tool: needle guide. "
    "Part: 1 fluid needle p10002, 1 needle spring p10003. After: 1.",
    "Install air regulator: screw the air regulator into the handle with two PTFE seals. Tool: valve driver. "
    "Part: 1 air regulator p10015, 2 PTFE seals p10005. After: 1.",
    "Mount trigger: set the trigger on the body and press in the trigger pin. Tool: trigger pin press. "
    "Part: 1 trigger p10006, 1 trigger pin p10007. After: 2, 3.",
    "Attach suction cup: screw the suction cup with its gasket onto the fluid inlet. Tool: torque wrench. "
    "Part: 1 suction cup p10016, 1 cup gasket p10017. After: 4.",
    "Screw on air cap: fit the air cap on the front of the gun and tighten it. Tool: torque wrench. "
    "Part: 1 air cap p10018. After: 4.",
    "Spray pattern test: spray a test panel and check the fan pattern and atomisation. Tool: spray test booth. "
    "After: 5, 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Suction feed spray gun SPG9 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the fluid passages free of grease.")
    for text in SPG9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind279"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "spg9-assembly.docx")
