"""Generate the Word document of the blind251 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hob5-assembly.docx (python-docx, heading, a note line and numbered paragraphs, no times).
The Markdown table (cnf8) and the numbered plain-text instruction (sbp3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HOB5_PARAS = [
    "Clamp filter box: clamp the filter box in the filter fixture. Tool: filter fixture. "
    "Part: 1 filter box p3190 (base).",
    "Insert motor unit: push the motor unit into the motor pocket of the box. Tool: motor seating tool. "
    "Part: 1 motor unit p3191. After: 1.",
    "Fit impeller: put the magnetic impeller on the ceramic shaft and set both in the motor well. "
    "Tool: impeller tweezers. Part: 1 magnetic impeller p3182, 1 ceramic shaft p3183. After: 2.",
    "Mount intake tube: push the intake tube onto the intake stub and snap the strainer on its end. "
    "Tool: hose pliers. Part: 1 intake tube p3192, 1 intake strainer p3193. After: 1.",
    "Close motor cover: press the O-ring into the cover groove and snap the motor cover over the well. "
    "Tool: O-ring pick. Part: 1 O-ring p3186, 1 motor cover p3194. After: 3, 4.",
    "Insert filter cartridges: slide the two filter cartridges into the box slots. Tool: cartridge guide. "
    "Part: 2 filter cartridges p3195. After: 5.",
    "Flow test: hang the filter on the test tank and check the flow over the spillway. Tool: flow gauge. "
    "After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hang-on-back filter HOB5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the impeller magnets away from the steel bench top.")
    for text in HOB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind251"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hob5-assembly.docx")
