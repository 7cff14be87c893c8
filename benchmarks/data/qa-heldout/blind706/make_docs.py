"""Generate the Word document of the blind706 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/jgb2-assembly.docx (python-docx: a heading, a note, numbered paragraphs; no times and
no predecessors, so the steps follow document order). The Markdown table (jga4), the CSV routing
sheet (alk7) and the numbered text (alf3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

JGB2_PARAS = [
    "Mount gaiter flange: place the heavy-duty flange on the joystick module in the locating fixture. "
    "Tool: locating fixture. Part: 1 heavy-duty flange p17134 (base).",
    "Press double-lip seal: press the double-lip seal into the flange bore. Tool: seal press. "
    "Part: 1 double-lip seal p17135.",
    "Fit bellows boot: pull the bellows boot over the joystick shaft and onto the seal collar. "
    "Tool: boot expander. Part: 1 bellows boot p17122.",
    "Crimp hose clamp: slide the hose clamp over the boot collar and crimp it shut. Tool: clamp crimper. "
    "Part: 1 hose clamp p17136.",
    "Screw retaining plate: fit the retaining plate over the boot rim and drive in the six screws. "
    "Tool: torque driver. Part: 1 retaining plate p17124, 6 M3 screws p17125.",
    "Check boot alignment: deflect the joystick to each end stop in the locating fixture and check the boot "
    "does not kink. Tool: locating fixture.",
    "Leak test: spray the gaiter with test fluid and check the boot and clamp for leaks. Tool: leak tester.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Heavy-duty joystick gaiter JGB2 — assembly instruction", level=1)
    doc.add_paragraph("Note: outdoor version, IPX4; use the double-lip seal only.")
    for text in JGB2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind706"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "jgb2-assembly.docx")
