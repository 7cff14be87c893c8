"""Generate the Word document of the blind135 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/prg8-assembly.docx (python-docx, heading, a note line and Word-numbered paragraphs,
no times, branch and join). The Markdown table (dph4), the CSV routing sheet (bnh6, no
predecessors: document order) and the numbered text (sfh3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PRG8_PARAS = [
    "Clamp regulator housing: clamp the regulator housing in the vise fixture. Tool: vise fixture. "
    "Part: 1 regulator housing p1030 (base).",
    "Insert valve seat: press the valve seat into the housing bore. Tool: seat press. "
    "Part: 1 valve seat p1011. After: 1.",
    "Fit valve cone: set the valve cone with its O-ring onto the seat. Tool: O-ring pick. "
    "Part: 1 valve cone p1031, 1 cone O-ring p1032. After: 2.",
    "Load regulating spring: compress the regulating spring into the spring bonnet. Tool: spring compressor. "
    "Part: 1 regulating spring p1033, 1 spring bonnet p1034. After: 1.",
    "Screw on bonnet: screw the spring bonnet onto the housing over the valve cone. Tool: strap wrench. "
    "After: 3, 4.",
    "Fit adjusting knob: thread the adjusting knob and the lock nut onto the bonnet spindle. Tool: socket wrench. "
    "Part: 1 adjusting knob p1035, 1 lock nut p1036. After: 5.",
    "Screw in pressure gauge: screw the pressure gauge with its seal ring into the gauge port. Tool: torque wrench. "
    "Part: 1 pressure gauge p1037, 1 gauge seal ring p1038. After: 1.",
    "Set outlet pressure: pressurise the regulator and turn the knob until the outlet reads 5 bar. "
    "Tool: pressure test bench. After: 6, 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pressure regulator PRG8 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the valve parts free of grease.")
    for text in PRG8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind135"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "prg8-assembly.docx")
