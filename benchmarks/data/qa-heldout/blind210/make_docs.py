"""Generate the Word document of the blind210 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clg6-assembly.docx (python-docx: a heading, a note line and Word-numbered paragraphs,
no times, no predecessors, so the steps follow document order).
The Markdown table (hhc4), the CSV routing sheet (tpv5) and the numbered text (vcr9) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLG6_PARAS = [
    "Mount ligature band: put the ligature band on the forming mandrel, open side up. Tool: forming mandrel. "
    "Part: 1 ligature band p9695 (base).",
    "Press screw barrels: press the two screw barrels into the band flanges. Tool: arbor press. "
    "Part: 2 screw barrels p9696.",
    "Insert thumb screws: turn one thumb screw into each barrel. Tool: torque screwdriver. "
    "Part: 2 thumb screws p9683.",
    "Fit pressure plate: clip the pressure plate inside the band opposite the screws. Tool: plate pliers. "
    "Part: 1 pressure plate p9697.",
    "Polish band: buff the outer face of the band to a high gloss. Tool: polishing wheel.",
    "Reed hold check: fit the ligature on a test mouthpiece with a reed, tighten the screws and check "
    "that the reed is held evenly. Tool: test mouthpiece.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Clarinet ligature CLG6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the plated parts in their trays until they are fitted.")
    for text in CLG6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind210"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "clg6-assembly.docx")
