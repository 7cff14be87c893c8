"""Generate the Word document of the blind281 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cpx6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
precedence: the steps run in document order). The Markdown table (drp2) and the CSV routing
sheet (spa5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CPX6_PARAS = [
    "Mount pump housing: clamp the pump housing in the housing fixture. Tool: housing fixture. "
    "Part: 1 pump housing p10045 (base).",
    "Press shaft seal: press the shaft seal into the housing neck. Tool: seal press. "
    "Part: 1 shaft seal p10041.",
    "Fit heater element: set the heater element with its gasket on the housing and drive in the four screws. "
    "Tool: torque driver. Part: 1 heater element p10046, 1 heater gasket p10047, 4 M4 screws p10044.",
    "Insert impeller: push the circulation impeller onto the motor shaft. Tool: impeller tool. "
    "Part: 1 circulation impeller p10048.",
    "Connect wiring harness: plug the wiring harness onto the heater and motor terminals. Tool: crimp pliers. "
    "Part: 1 wiring harness p10049.",
    "Insulation test: apply the test voltage between the terminals and the housing. Tool: hipot tester.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Circulation pump CPX6 — assembly instruction", level=1)
    doc.add_paragraph("Dishwasher circulation pump with integrated heater. Do the steps in the order listed.")
    for text in CPX6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind281"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cpx6-assembly.docx")
