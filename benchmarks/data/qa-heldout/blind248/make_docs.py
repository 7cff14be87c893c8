"""Generate the Word document of the blind248 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/otr4-assembly.docx (python-docx, heading, a note and numbered paragraphs with
Tool/Part/Time/After). The Markdown table (gdb7) and the numbered plain text (gch3) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

OTR4_PARAS = [
    "Clamp rail sections: lay both rail sections end to end in the rail fixture. Tool: rail fixture. "
    "Part: 2 rail sections p2587 (base). Time: 30 s.",
    "Fit rail joiner: slide the rail joiner over the seam between the two sections. Tool: rubber mallet. "
    "Part: 1 rail joiner p2588. Time: 45 s. After: 1.",
    "Insert carriage trolley: slide the carriage trolley into the rail from the open end. Tool: rail fixture. "
    "Part: 1 carriage trolley p2589. Time: 25 s. After: 1.",
    "Fit end stops: knock both end stops into the rail ends so the trolley cannot run out. Tool: rubber mallet. "
    "Part: 2 end stops p2591. Time: 20 s. After: 3.",
    "Bolt header bracket: fasten the header bracket to the front of the rail with four screws. Tool: torque driver. "
    "Part: 1 header bracket p2590, 4 M6 screws p2584. Time: 1.5 min. After: 2, 4.",
    "Check rail straightness: lay a straightedge along the rail and measure the largest gap. Tool: feeler gauge. "
    "Time: 2 min. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Opener T-rail OTR4 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the rail sections.")
    for text in OTR4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind248"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "otr4-assembly.docx")
