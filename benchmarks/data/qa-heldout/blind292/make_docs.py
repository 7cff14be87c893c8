"""Generate the Word document of the blind292 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tru3-assembly.docx (python-docx, heading and numbered paragraphs, times in seconds).
The Markdown table (cdo8) and the numbered plain-text sequence (vcp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TRU3_PARAS = [
    "Clamp carriage body: set the roller carriage body in the roller fixture. Tool: roller fixture. "
    "Part: 1 carriage body p10230 (base). Time: 20 s.",
    "Press roller bearings: press the sealed bearings into both main rollers. Tool: arbor press. "
    "Part: 2 main rollers p10231, 4 sealed ball bearings p10232. Time: 75 s. After: 1.",
    "Fit eccentric counter roller: put the counter roller on the eccentric bolt under the carriage. "
    "Tool: hex key set. Part: 1 eccentric counter roller p10233, 1 eccentric bolt p10234. Time: 40 s. After: 1.",
    "Bolt main rollers: bolt both main rollers onto the carriage body. Tool: torque wrench. "
    "Part: 2 M8 hex bolts p10221. Time: 50 s. After: 2.",
    "Set roller clearance: turn the eccentric until the counter roller clears the track by 0.5 mm. "
    "Tool: feeler gauge. Time: 35 s. After: 3, 4.",
    "Rolling check: run the carriage along the test track and listen for noise. Tool: test track. "
    "Time: 60 s. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Door track roller unit TRU3 — assembly instruction", level=1)
    for text in TRU3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind292"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tru3-assembly.docx")
