"""Generate the Word document of the blind297 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hlm5-assembly.docx (python-docx, heading, a note and numbered paragraphs; no times, no
predecessors: the steps follow document order). The Markdown table (rcf2) and the CSV routing sheet
(qpc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HLM5_PARAS = [
    "Mount lever body: clamp the lever body in the lever fixture. Tool: lever fixture. "
    "Part: 1 lever body p10313 (base).",
    "Insert master piston: push the master piston with its cup seals into the master bore. Tool: piston press. "
    "Part: 1 master piston p10314.",
    "Fit return spring: hook the return spring behind the master piston. Tool: spring hook. "
    "Part: 1 return spring p10315.",
    "Install circlip: secure the master piston in the bore with the circlip. Tool: circlip pliers. "
    "Part: 1 circlip p10316.",
    "Attach lever blade: set the lever blade in the body and press the pivot pin through both. Tool: pin press. "
    "Part: 1 lever blade p10317, 1 pivot pin p10318.",
    "Fit reservoir cap: place the diaphragm reservoir cap on the body and tighten its screws. Tool: torx driver. "
    "Part: 1 reservoir cap p10319.",
    "Fill and bleed: fill the reservoir with mineral oil and bleed the master cylinder. Tool: bleed kit. "
    "Part: 1 mineral oil fill p10306.",
    "Lever feel check: pull the lever on the test rig and check the free stroke and bite point. "
    "Tool: lever test rig.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hydraulic MTB brake master lever HLM5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep brake fluid off the lever blade grip.")
    for text in HLM5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind297"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hlm5-assembly.docx")
