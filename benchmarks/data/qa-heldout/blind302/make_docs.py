"""Generate the Word document of the blind302 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/flj7-assembly.docx (python-docx, heading, a note and numbered paragraphs, times in seconds,
predecessors given). The Markdown table (swf4) and the numbered plain text (brw5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FLJ7_PARAS = [
    "Load hinge housing: clamp the left hinge housing in the joint fixture, pivot bore up. Tool: joint fixture. "
    "Part: 1 hinge housing p10389 (base). Time: 20 s.",
    "Insert lock spring: drop the lock spring into the spring pocket of the housing. Tool: spring tweezers. "
    "Part: 1 lock spring p10390. Time: 25 s. After: 1.",
    "Fit lock pawl: set the lock pawl over the spring and push it down until it latches. Tool: pawl press. "
    "Part: 1 lock pawl p10391. Time: 30 s. After: 2.",
    "Grease pivot disc: grease both faces of the pivot disc and lay it in the pivot bore. Tool: grease dispenser. "
    "Part: 1 pivot disc p10392, 1 hinge grease p10393. Time: 35 s. After: 1.",
    "Close hinge cover: fit the hinge cover and drive in the three cover screws. Tool: torque driver. "
    "Part: 1 hinge cover p10394, 3 M5 screws p10385. Time: 55 s. After: 3, 4.",
    "Attach release button: snap the release button onto the cover. Tool: snap fixture. "
    "Part: 1 release button p10395. Time: 15 s. After: 5.",
    "Fold cycle test: fold and unfold the joint ten times and check that the lock engages every time. "
    "Tool: fold test rig. Time: 90 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stroller fold lock joint FLJ7 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep grease away from the lock pawl teeth.")
    for text in FLJ7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind302"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "flj7-assembly.docx")
