"""Generate the Word document of the blind293 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/swn5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (tkn4), the CSV routing sheet (gnz7) and the numbered text (pnc2) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SWN5_PARAS = [
    "Clamp swan neck body: clamp the swan neck body in the neck fixture. Tool: neck fixture. "
    "Part: 1 swan neck body p10251 (base).",
    "Insert water tubes: push the two water tubes into the cooling channels of the body. Tool: tube pliers. "
    "Part: 2 water tubes p10252. After: 1.",
    "Fit liner guide: insert the liner guide into the wire channel. Tool: liner pusher. "
    "Part: 1 liner guide p10253. After: 1.",
    "Braze end fitting: braze the end fitting over the tube ends at the rear of the body. Tool: brazing torch. "
    "Part: 1 end fitting p10254, 1 silver solder ring p10242. After: 2, 3.",
    "Fit rear O-rings: roll the three O-rings into the grooves of the end fitting. Tool: O-ring cone. "
    "Part: 3 O-rings p10244. After: 4.",
    "Mount gas diffuser: screw the gas diffuser onto the neck tip and tighten it. Tool: torque wrench. "
    "Part: 1 gas diffuser p10255. After: 4.",
    "Flow test: run coolant through the neck and read the flow rate. Tool: flow meter. After: 5, 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Water-cooled MIG swan neck SWN5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear heat-resistant gloves at the brazing station.")
    for text in SWN5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind293"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "swn5-assembly.docx")
