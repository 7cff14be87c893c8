"""Generate the Word document of the blind298 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fdc6-assembly.docx (python-docx, heading, a note and numbered paragraphs, times in seconds,
predecessors given). The Markdown table (lbk3) and the numbered plain text (dfb5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FDC6_PARAS = [
    "Load carrier bar: clamp the feed carrier bar in the carrier fixture, dog seat up. Tool: carrier fixture. "
    "Part: 1 feed carrier bar p10328 (base). Time: 15 s.",
    "Press pivot bushing: press the bronze pivot bushing into the eye of the carrier bar. Tool: bushing press. "
    "Part: 1 pivot bushing p10329. Time: 35 s. After: 1.",
    "Fit feed dog: set the feed dog on its seat and drive in the two screws. Tool: torque driver. "
    "Part: 1 feed dog p10330, 2 M2 screws p10327. Time: 50 s. After: 1.",
    "Insert cam follower: push the cam follower pin through the rear of the bar. Tool: pin pusher. "
    "Part: 1 cam follower pin p10331. Time: 25 s. After: 2.",
    "Set dog height: shim the feed dog until its teeth stand 0.9 mm above the gauge plate. Tool: height gauge. "
    "Part: 2 height shims p10332. Time: 70 s. After: 3, 4.",
    "Oil pivot: oil the pivot bushing and the follower pin. Tool: oiler. "
    "Part: 1 machine oil p10333. Time: 20 s. After: 5.",
    "Feed motion test: cycle the carrier on the cam rig and check the dog stroke. Tool: cam test rig. "
    "Time: 90 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Feed dog carrier FDC6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep oil off the feed dog teeth.")
    for text in FDC6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind298"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fdc6-assembly.docx")
