"""Generate the Word document of the blind112 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clh9-work-instruction.docx (python-docx: heading, a note paragraph, Word-numbered
paragraphs `Operation: description. Tool: ... Part: ... Time: N s. After: ...`).
The Markdown table (hqc2), the CSV routing sheet (ith6) and the numbered text (btd3) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLH9_PARAS = [
    "Mount heat sink: place the aluminium heat sink in the head fixture. Tool: head fixture. "
    "Part: 1 heat sink p9920 (base). Time: 25 s.",
    "Apply thermal paste: dispense a dot of thermal paste on the LED seat. Tool: paste dispenser. "
    "Part: 1 thermal paste p9921. Time: 20 s. After: 1.",
    "Place LED board: set the blue LED board on the paste and press it flat. Tool: ESD tweezers. "
    "Part: 1 LED board p9922. Time: 35 s. After: 2.",
    "Fit lens holder: put the lens holder over the LED board and drive in the two screws. Tool: torque driver. "
    "Part: 1 lens holder p9923, 2 M1.4 screws p9916. Time: 50 s. After: 3.",
    "Insert collimating lens: seat the collimating lens in the lens holder. Tool: lens suction cup. "
    "Part: 1 collimating lens p9924. Time: 30 s. After: 4.",
    "Route flex cable: thread the flex cable through the head neck. Tool: ESD tweezers. "
    "Part: 1 flex cable p9925. Time: 40 s. After: 1.",
    "Solder flex cable: solder the flex cable to the LED board pads. Tool: soldering iron. "
    "Time: 60 s. After: 3, 6.",
    "Irradiance test: switch the head on and measure the irradiance at the lens. Tool: radiometer. "
    "Time: 45 s. After: 5, 7.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: curing light head CLH9", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap and blue-light safety glasses at this station.")
    for text in CLH9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind112"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "clh9-work-instruction.docx")
