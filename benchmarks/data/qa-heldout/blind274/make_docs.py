"""Generate the Word document of the blind274 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dbp2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (bgp4) and the numbered plain text (fsw6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DBP2_PARAS = [
    "Mount pump body: clamp the pump body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 pump body p8997 (base).",
    "Fit diaphragm: lay the diaphragm over the pump chamber and press its bead into the groove. Tool: seal press. "
    "Part: 1 diaphragm p8998. After: 1.",
    "Insert check valves: press both check valves into the inlet and outlet ports. Tool: valve inserter. "
    "Part: 2 check valves p8999. After: 1.",
    "Screw pump cover: set the pump cover on the body and tighten the six screws crosswise. Tool: torque driver. "
    "Part: 1 pump cover p8987, 6 stainless screws p8985. After: 2, 3.",
    "Crimp motor leads: crimp the butt connectors onto the motor leads. Tool: crimp tool. "
    "Part: 2 butt connectors p8984. After: 4.",
    "Fit hose barbs: screw the two hose barbs into the inlet and outlet ports. Tool: open-end wrench. "
    "Part: 2 hose barbs p8988. After: 4.",
    "Flow test: run the pump on the test rig and check the housing for leaks. Tool: leak tester. After: 5, 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Diaphragm bilge pump DBP2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the diaphragm free of grease.")
    for text in DBP2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind274"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dbp2-assembly.docx")
