"""Generate the Word document of the blind43 held-out set (run from this folder).

    /work/wt/lead8/.venv/bin/python make_docs.py

Writes docs/smu5-work-instruction.docx (python-docx, a heading, a note and numbered paragraphs, no table,
no predecessors: the steps run in document order). The Markdown table, the CSV routing sheet and the
prose text in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SMU5_PARAS = [
    "Mount housing: set the metering housing in the nest fixture, seed inlet up. Tool: nest fixture. "
    "Part: 1 metering housing p4740. Time: 20 s.",
    "Insert drive shaft: press the drive shaft with its ball bearing into the housing boss. Tool: arbor press. "
    "Part: 1 drive shaft p4741, 1 ball bearing p4742. Time: 45 s.",
    "Fit seed disc: place the seed disc on the hub of the drive shaft and turn it until the pins engage. "
    "Tool: disc locating gauge. Part: 1 seed disc p4743. Time: 30 s.",
    "Install singulator: clip the singulator onto the housing wall next to the disc. Tool: hex key. "
    "Part: 1 singulator p4744. Time: 1 min.",
    "Fit vacuum seal: press the vacuum seal ring into the groove of the housing cover. Tool: seal press. "
    "Part: 1 vacuum seal p4745, 1 housing cover p4746. Time: 40 s.",
    "Close cover: put the cover on the housing and drive in the six screws. Tool: electric screwdriver. "
    "Part: 6 self-tapping screws p4707. Time: 1.5 min.",
    "Mount drive sprocket: slide the drive sprocket onto the outer shaft end and lock it with the set screw. "
    "Tool: hex key. Part: 1 drive sprocket p4747, 1 set screw p4748. Time: 35 s.",
    "Calibration run: run the unit on the calibration stand with test seed and check the seed spacing. "
    "Tool: calibration stand. Time: 2 min.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Seed metering unit SMU5", level=1)
    doc.add_paragraph("Note: keep the seed disc free of grease.")
    for text in SMU5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind43"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "smu5-work-instruction.docx")
