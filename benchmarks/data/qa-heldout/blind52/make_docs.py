"""Generate the Word document of the blind52 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tta6-assembly.docx (python-docx: heading, a note, Word-numbered paragraphs, no times,
predecessors in After:). The Markdown table (wdm3), the CSV routing sheet (rws2) and the numbered
plain-text instruction (spi8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TTA6_PARAS = [
    "Clamp actuator housing: clamp the actuator housing in the holding fixture. Tool: holding fixture. "
    "Part: 1 actuator housing p5521 (base).",
    "Insert hydraulic piston: push the piston with its rings into the cylinder bore. Tool: piston sleeve. "
    "Part: 1 hydraulic piston p5522, 2 piston rings p5523. After: 1.",
    "Mount solenoid coil: slide the solenoid coil onto the valve stem. Tool: holding fixture. "
    "Part: 1 solenoid coil p5524. After: 1.",
    "Crimp coil leads: crimp a ring terminal onto each coil lead. Tool: crimping tool. "
    "Part: 2 ring terminals p5525. After: 2, 3.",
    "Fit rod seal: press the rod seal into the housing nose. Tool: seal press. "
    "Part: 1 rod seal p5526. After: 4.",
    "Bolt mounting bracket: fit the transom bracket and tighten the four bolts. Tool: torque wrench. "
    "Part: 1 mounting bracket p5527, 4 M8 bolts p5528. After: 5.",
    "Fill hydraulic oil: fill the reservoir with hydraulic oil and bleed it. Tool: oil filling pump. "
    "Part: 1 hydraulic oil p5529. After: 6.",
    "Stroke test: run the actuator through full stroke ten times and check for leaks. Tool: stroke test rig. "
    "After: 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Trim tab actuator TTA6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses when handling pressurised oil.")
    for text in TTA6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind52"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tta6-assembly.docx")
