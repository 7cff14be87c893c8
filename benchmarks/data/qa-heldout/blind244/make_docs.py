"""Generate the Word document of the blind244 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcm9-assembly.docx (python-docx, heading, a note and numbered paragraphs, times in seconds).
The Markdown table (pjg7) and the numbered plain-text instruction (sfg3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCM9_PARAS = [
    "Clamp master body: clamp the master body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 master body p2187 (base). Time: 30 s.",
    "Insert locking piston: fit the piston seal on the locking piston and press it into the body. Tool: seal press. "
    "Part: 1 locking piston p2188, 1 piston seal p2182. Time: 50 s. After: 1.",
    "Load locking balls: drop the six locking balls into the ball cage. Tool: ball loading funnel. "
    "Part: 6 locking balls p2189. Time: 40 s. After: 2.",
    "Fit signal module: mount the signal module on the side face and tighten its two screws. Tool: torque driver. "
    "Part: 1 signal module p2190, 2 M4 socket screws p2186. Time: 60 s. After: 1.",
    "Mount air coupling: screw the air coupling block onto the air ports. Tool: torque driver. "
    "Part: 1 air coupling block p2191. Time: 35 s. After: 1.",
    "Close cover plate: place the cover plate and drive in the four M3 screws. Tool: electric screwdriver. "
    "Part: 1 cover plate p2192, 4 M3 screws p2193. Time: 45 s. After: 3, 4, 5.",
    "Leak test: pressurise the locking circuit to 6 bar and measure the pressure drop. Tool: leak tester. "
    "Time: 120 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tool changer master module TCM9 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the locking balls lightly before loading.")
    for text in TCM9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind244"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tcm9-assembly.docx")
