"""Generate the Word document of the blind255 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/vtb4-assembly.docx (python-docx, heading and numbered paragraphs, times in seconds, After: refs).
The Markdown table (pnc7) and the numbered plain-text instruction (ccy3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VTB4_PARAS = [
    "Mount manifold base: clamp the manifold base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 manifold base p4790 (base). Time: 25 s.",
    "Fit port O-rings: place an O-ring in each of the six valve ports. Tool: O-ring pick. "
    "Part: 6 O-rings p4791. Time: 40 s. After: 1.",
    "Mount solenoid valves: set the four solenoid valves on the manifold and drive in the valve screws. "
    "Tool: torque wrench. Part: 4 solenoid valves p4792, 8 valve screws p4793. Time: 150 s. After: 2.",
    "Plug interface module: push the electrical interface module onto the end of the base. Tool: assembly fixture. "
    "Part: 1 interface module p4794. Time: 35 s. After: 1.",
    "Connect valve coils: plug each coil connector into the interface module. Tool: connector pliers. "
    "Time: 60 s. After: 3, 4.",
    "Fit end plates: screw the two end plates onto the manifold. Tool: torque wrench. "
    "Part: 2 end plates p4795. Time: 45 s. After: 5.",
    "Leak test: pressurise the terminal and switch every valve once, checking for leaks. Tool: leak tester. "
    "Time: 120 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Valve terminal VTB4 — assembly instruction", level=1)
    doc.add_paragraph("Note: blow out every port with clean air before assembly.")
    for text in VTB4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind255"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "vtb4-assembly.docx")
