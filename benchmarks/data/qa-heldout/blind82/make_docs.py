"""Generate the Word document of the blind82 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hpf6-assembly.docx (python-docx, heading, a note and numbered paragraphs; no times and
no After fields, so the steps run in document order). The Markdown table (gbn5) and the numbered
plain-text work instruction (rvh8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HPF6_PARAS = [
    "Mount fan bracket: clamp the fan bracket in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 fan bracket p7540 (base).",
    "Fit fan motor: set the fan motor on the bracket and drive in the four screws. Tool: torque driver. "
    "Part: 1 fan motor p7541, 4 M4 screws p7510.",
    "Press impeller: press the fan impeller onto the motor shaft. Tool: hub press. "
    "Part: 1 fan impeller p7542.",
    "Balance impeller: spin the impeller on the balancing machine and clip on the balance weights. "
    "Tool: balancing machine. Part: 2 balance clips p7543.",
    "Mount fan guard: snap the fan guard over the impeller. Tool: snap fixture. Part: 1 fan guard p7544.",
    "Route motor cable: plug in the motor cable and tie it to the bracket. Tool: cable tie gun. "
    "Part: 1 motor cable p7545, 3 cable ties p7546.",
    "Vibration test: run the fan at rated speed and measure the vibration. Tool: vibration meter.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Heat pump fan unit HPF6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the impeller.")
    for text in HPF6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind82"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hpf6-assembly.docx")
