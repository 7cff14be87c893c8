"""Generate the Word document of the blind236 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bra3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: the steps follow document order). The Markdown table (bla4) and the numbered
plain-text instruction (hds7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BRA3_PARAS = [
    "Clamp gearbox housing: clamp the gearbox housing in the actuator fixture. Tool: actuator fixture. "
    "Part: 1 gearbox housing p1596 (base).",
    "Insert worm gear: push the worm gear onto its shaft in the housing. Tool: gear press. "
    "Part: 1 worm gear p1597.",
    "Grease gearbox: apply grease to the teeth of the worm gear. Tool: grease dispenser.",
    "Press spindle bearing: press the spindle bearing into the output bore. Tool: bearing press. "
    "Part: 1 spindle bearing p1581.",
    "Mount motor: set the DC motor on the gearbox and drive in the four screws. Tool: torque driver. "
    "Part: 1 DC motor p1584, 4 M3 screws p1585.",
    "Fit gearbox cover: snap the gearbox cover over the gears. Tool: snap fixture. "
    "Part: 1 gearbox cover p1598.",
    "Fit end cap: push the end cap over the spindle end until it clicks. Tool: snap fixture. "
    "Part: 1 end cap p1599.",
    "Stroke test: run the actuator from end to end and record the stroke. Tool: load test rig.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Backrest actuator BRA3 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease is applied by the station dispenser only.")
    for text in BRA3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind236"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bra3-assembly.docx")
