"""Generate the Word document of the blind295 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mdk7-assembly.docx (python-docx, heading, a note and numbered paragraphs, times in seconds,
predecessors given). The Markdown table (bah4) and the numbered plain text (bsa3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MDK7_PARAS = [
    "Load deck shell: clamp the steel deck shell upside down in the deck fixture. Tool: deck fixture. "
    "Part: 1 deck shell p10269 (base). Time: 25 s.",
    "Rivet mulching baffle: rivet the mulching baffle to the inside of the deck dome. Tool: rivet tool. "
    "Part: 1 mulching baffle p10270, 6 rivets p10271. Time: 55 s. After: 1.",
    "Mount spindle housing: bolt the spindle housing to the deck centre with four bolts. Tool: torque wrench. "
    "Part: 1 spindle housing p10272, 4 M8 bolts p10267. Time: 50 s. After: 2.",
    "Fit height adjusters: fit both height adjuster levers to the deck side with shoulder bolts. Tool: torque wrench. "
    "Part: 2 height adjuster levers p10273, 2 shoulder bolts p10274. Time: 35 s. After: 1.",
    "Install mulching blade: fit the mulching blade on the spindle and tighten the blade bolt. Tool: blade wrench. "
    "Part: 1 mulching blade p10275, 1 blade bolt p10276. Time: 40 s. After: 3, 4.",
    "Grease spindle: grease the spindle housing through its nipple. Tool: grease gun. "
    "Part: 1 lithium grease p10268. Time: 15 s. After: 5.",
    "Blade balance check: check the blade balance and the tip height on the balance gauge. Tool: balance gauge. "
    "Time: 30 s. After: 6.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Mulching deck MDK7 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the blade.")
    for text in MDK7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind295"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mdk7-assembly.docx")
