"""Generate the Word and Excel documents of the blind87 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/knt6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/fss3-work-instruction.xlsx (openpyxl, one sheet with a
title row and a step table, times in minutes). The Markdown table (htl4) and the CSV routing
sheet (dca2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KNT6_PARAS = [
    "Mount knotter frame: clamp the knotter frame in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 knotter frame p7841 (base).",
    "Press shaft bearing: press the ball bearing into the frame boss. Tool: bearing press. "
    "Part: 1 ball bearing p7842.",
    "Insert knotter shaft: tap the knotter shaft through the bearing. Tool: soft mallet. "
    "Part: 1 knotter shaft p7843.",
    "Fit bill hook: slide the bill hook onto the shaft and secure it with the circlip. Tool: circlip pliers. "
    "Part: 1 bill hook p7844, 1 circlip p7806.",
    "Fit twine holder: set the twine disc and the holder spring on the holder shaft. Tool: spring tensioner. "
    "Part: 1 twine disc p7845, 1 holder spring p7846.",
    "Mount knife arm: bolt the knife arm to the frame with the two bolts. Tool: socket wrench. "
    "Part: 1 knife arm p7847, 2 M8 bolts p7848.",
    "Grease knotter: grease every nipple on the knotter until fresh grease shows. Tool: grease gun.",
    "Tie test: crank the knotter through ten tie cycles with twine and inspect each knot. Tool: hand crank.",
]

FSS3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Mount gearbox", "Place the angle gearbox on the spinner stand", "spinner stand",
     "1 angle gearbox p7861 (base)", 1, ""),
    (2, "Fit drive shaft", "Slide the drive shaft into the gearbox input and lock it with the circlip",
     "circlip pliers", "1 drive shaft p7862; 1 circlip p7806", 1.5, "1"),
    (3, "Mount spinner disc", "Fit the spinner disc on the output flange and torque the six bolts",
     "torque wrench", "1 spinner disc p7863; 6 M8 bolts p7848", 2, "1"),
    (4, "Bolt on vanes", "Bolt the four spreading vanes onto the spinner disc", "socket wrench",
     "4 spreading vanes p7864; 8 vane bolts p7865", 3, "3"),
    (5, "Fit agitator", "Push the agitator onto the gearbox top shaft and drive in the roll pin", "pin punch",
     "1 agitator p7866; 1 roll pin p7867", 1, "1"),
    (6, "Fit deflector guard", "Bolt the deflector guard over the spinner disc", "socket wrench",
     "1 deflector guard p7868", 1.5, "4; 5"),
    (7, "Spin test", "Drive the spinner at 540 rpm and check for vibration", "PTO test stand", "", 2, "2; 6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Baler knotter KNT6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the knife arm.")
    for text in KNT6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind87"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "FSS3"
    ws.append(["Work instruction: fertiliser spreader spinner FSS3"])
    ws.append([])
    for row in FSS3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "knt6-assembly.docx")
    make_xlsx(DOCS / "fss3-work-instruction.xlsx")
