"""Generate the Word document of the blind108 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gdk5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (umm8) and the numbered plain-text steps (paq3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GDK5_PARAS = [
    "Mount damper plate: clamp the upper damper plate in the gimbal fixture. Tool: gimbal fixture. "
    "Part: 1 upper damper plate p9621 (base).",
    "Insert damper balls: press the four silicone damper balls into the upper plate. Tool: ball insertion tool. "
    "Part: 4 silicone damper balls p9622. After: 1.",
    "Fit anti-drop pins: push the two anti-drop pins through the plate. Tool: pin punch. "
    "Part: 2 anti-drop pins p9623. After: 1.",
    "Join lower plate: snap the lower damper plate onto the damper balls. Tool: ball insertion tool. "
    "Part: 1 lower damper plate p9624. After: 2, 3.",
    "Secure camera bracket: fasten the camera bracket to the lower plate with two screws. Tool: torque driver. "
    "Part: 1 camera bracket p9625, 2 M3 screws p9605. After: 4.",
    "Route flex cable: lead the gimbal flex cable through the cable clip. Tool: ESD tweezers. "
    "Part: 1 flex cable p9626, 1 cable clip p9627. After: 4.",
    "Sway test: shake the assembly on the vibration table and check the damping. Tool: vibration table. After: 5, 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Gimbal damper kit GDK5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the silicone damper balls with clean gloves.")
    for text in GDK5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind108"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "gdk5-assembly.docx")
