"""Generate the Word document of the blind232 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ebc29-assembly.docx (python-docx, heading and numbered paragraphs, times in seconds,
After: predecessors). The Markdown table (ebp47) and the numbered plain text (cpm6) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EBC29_PARAS = [
    "Place base housing: set the charger base housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 charger base housing p1526 (base). Time: 20 s.",
    "Mount power board: lay the power board on the standoffs and drive in the four screws. Tool: torque driver. "
    "Part: 1 power board p1527, 4 M3 screws p1530. Time: 60 s. After: 1.",
    "Fit cooling fan: clip the cooling fan into its bracket. Tool: fan bracket jig. "
    "Part: 1 cooling fan p1528. Time: 35 s. After: 1.",
    "Solder output cable: solder the output cable to the board output pads. Tool: soldering iron. "
    "Part: 1 output cable p1529. Time: 80 s. After: 2.",
    "Connect fan lead: crimp the fan lead and plug it into the board header. Tool: crimp pliers. "
    "Time: 25 s. After: 3, 4.",
    "Close top cover: put the top cover on and drive in the four screws. Tool: torque driver. "
    "Part: 1 top cover p1531, 4 M3 screws p1530. Time: 45 s. After: 5.",
    "Hi-pot test: apply the test voltage between mains and output and check the leakage. Tool: hi-pot tester. "
    "Time: 90 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("E-bike charger EBC29 — assembly instruction", level=1)
    doc.add_paragraph("Note: unplug the test station before opening the cover.")
    for text in EBC29_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind232"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ebc29-assembly.docx")
