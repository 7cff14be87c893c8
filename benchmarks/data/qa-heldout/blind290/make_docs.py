"""Generate the Word document of the blind290 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mbx6-assembly.docx (python-docx, heading, a note and numbered paragraphs, times in seconds,
predecessors given). The Markdown table (kwg8) and the numbered plain text (bsc9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MBX6_PARAS = [
    "Load lift housing: clamp the lift housing in the lift fixture, motor flange up. Tool: lift fixture. "
    "Part: 1 lift housing p10189 (base). Time: 20 s.",
    "Insert lift screw: thread the lift screw into the housing. Tool: shaft guide. "
    "Part: 1 lift screw p10190. Time: 30 s. After: 1.",
    "Press screw bushings: press both bronze bushings over the ends of the lift screw. Tool: bearing press. "
    "Part: 2 bronze bushings p10191. Time: 45 s. After: 2.",
    "Fit drive pinion: push the drive pinion onto the motor stub. Tool: pinion tool. "
    "Part: 1 drive pinion p10192. Time: 25 s. After: 1.",
    "Grease gear train: grease the pinion and the screw thread. Tool: grease dispenser. "
    "Part: 1 gear grease p10183. Time: 35 s. After: 3, 4.",
    "Mount lift arm: fit the lift arm on the screw nut and drive in the four arm screws. Tool: torque driver. "
    "Part: 1 lift arm p10193, 4 M4 screws p10188. Time: 50 s. After: 5.",
    "Stroke test: run the arm through its full stroke and check the end positions. Tool: lift test gauge. "
    "Time: 60 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bowl lift gearbox MBX6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep grease off the bowl arm contact faces.")
    for text in MBX6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind290"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mbx6-assembly.docx")
