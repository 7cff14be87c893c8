"""Generate the Word document of the blind260 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bfs5-assembly.docx (python-docx, heading, note line and numbered paragraphs, no times).
The Markdown table (tjh8) and the plain-text numbered process (pgm6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BFS5_PARAS = [
    "Clamp hinge bracket: set the hinge bracket in the hinge fixture and lock the toggle clamps. "
    "Tool: hinge fixture. Part: 1 hinge bracket p4987 (base).",
    "Press in bushings: press a bronze bushing into each of the two hinge eyes. Tool: assembly press. "
    "Part: 2 bronze bushings p4988. After: 1.",
    "Hook breakaway spring: hook the breakaway spring between the bracket lug and the spring anchor. "
    "Tool: spring hook. Part: 1 breakaway spring p4989. After: 1.",
    "Drive hinge pin: drive the hinge pin through both bushings until the head sits flat. "
    "Tool: soft-face mallet. Part: 1 hinge pin p4991. After: 2.",
    "Bolt outer boom arm: bolt the outer boom arm to the hinge bracket with the four M8 bolts. "
    "Tool: torque wrench. Part: 1 outer boom arm p4992, 4 M8 hex bolts p4990. After: 3, 4.",
    "Fit grease nipple: screw the grease nipple into the head of the hinge pin. Tool: open-end spanner. "
    "Part: 1 grease nipple p4993. After: 5.",
    "Grease hinge: pump grease into the nipple until fresh grease shows at both bushings. "
    "Tool: grease gun. After: 6.",
    "Fold check: fold the arm in and out three times and check that the breakaway releases and resets. "
    "Tool: spring scale. After: 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Boom fold hinge BFS5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety gloves when hooking the spring.")
    for text in BFS5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind260"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bfs5-assembly.docx")
