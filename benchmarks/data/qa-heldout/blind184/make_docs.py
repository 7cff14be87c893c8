"""Generate the Word document of the blind184 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clk5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (crh3) and the numbered plain-text instruction (cis9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLK5_PARAS = [
    "Mount lock housing: clamp the lock housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 lock housing p6570 (base).",
    "Press bolt bushing: press the bolt bushing into the housing bore. Tool: arbor press. "
    "Part: 1 bolt bushing p6571. After: 1.",
    "Insert latch bolt: slide the latch bolt and its return spring through the bushing. Tool: assembly fixture. "
    "Part: 1 latch bolt p6572, 1 return spring p6573. After: 2.",
    "Fasten solenoid: set the lock solenoid in the housing pocket and tighten the two M4 socket screws. "
    "Tool: torque driver. Part: 1 lock solenoid p6574, 2 M4 socket screws p6565. After: 1.",
    "Solder solenoid leads: solder the solenoid leads to the connector board. Tool: soldering iron. "
    "Part: 1 connector board p6575. After: 4.",
    "Couple plunger link: hook the solenoid plunger link onto the latch bolt. Tool: link pliers. "
    "Part: 1 plunger link p6576. After: 3, 5.",
    "Attach lid sensor: screw the lid position sensor onto the housing. Tool: torque driver. "
    "Part: 1 lid position sensor p6577, 2 M2.5 screws p6578. After: 6.",
    "Function test: energise the solenoid and check the bolt travel and the sensor signal. Tool: multimeter. "
    "After: 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Centrifuge lid lock CLK5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the solenoid leads away from the bolt spring.")
    for text in CLK5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind184"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "clk5-assembly.docx")
