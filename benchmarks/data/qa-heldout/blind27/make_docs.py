"""Generate the Word document of the blind27 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/cju5-work-instruction.docx (python-docx: a heading, a note and numbered paragraphs in
Word's list numbering, no table). The Markdown table, the CSV routing sheet and the prose text in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CJU5_PARAS = [
    "Mount motor base: place the motor base in the holding fixture. Tool: holding fixture. "
    "Part: 1 motor base p3941. Time: 25 s.",
    "Install gear motor: screw the gear motor into the motor base. Tool: torque screwdriver. "
    "Part: 1 gear motor p3942, 3 self-tapping screws p3943. Time: 1 min. After: 1.",
    "Fit spout: push the drip-stop spout into the side opening of the base. Tool: hand press. "
    "Part: 1 drip-stop spout p3944. Time: 0:20. After: 1.",
    "Attach juice container: set the juice container onto the base and lock it on the bayonet. "
    "Part: 1 juice container p3945. Time: 30 s. After: 2, 3.",
    "Fit shaft seal: slide the shaft seal over the motor shaft down to the container floor. "
    "Tool: seal installation sleeve. Part: 1 shaft seal p3946. Time: 35 s. After: 4.",
    "Insert filter and cones: place the pulp filter in the container and put both reamer cones on the shaft. "
    "Part: 1 pulp filter p3947, 2 reamer cones p3948. Time: 40 s. After: 5.",
    "Fit dust cover: put the dust cover over the cones. Part: 1 dust cover p3949. Time: 10 s. After: 6.",
    "Run test: run the motor in both directions under load and check the direction change. Tool: test bench. "
    "Time: 1.5 min. After: 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: citrus juicer CJU5", level=1)
    doc.add_paragraph("Note: check the bayonet of every juice container for flash before use.")
    for text in CJU5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind27"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cju5-work-instruction.docx")
