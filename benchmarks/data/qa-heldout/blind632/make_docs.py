"""Generate the Excel and Word documents of the blind632 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gkr7-routing.xlsx (openpyxl: a title row, then a step table with op codes 10-70, times in
seconds, Preceding ops) and docs/frc2-assembly.docx (python-docx: a heading and numbered paragraphs,
no times). The Markdown table (wia4) and the prose text (bia5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GKR7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load gear housing", "Place the gear housing in the crank fixture, open side up.", "crank fixture",
     "1 gear housing p15888 (base)", 15, ""),
    (20, "Press drive pinion", "Press the drive pinion onto the input shaft.", "arbor press",
     "1 drive pinion p15889; 1 input shaft p15890", 40, "10"),
    (30, "Grease ring gear", "Grease the ring gear teeth and drop the gear into the housing.", "grease gun",
     "1 ring gear p15891", 60, "10"),
    (40, "Close gear cover", "Put the gear cover on the housing and drive in the four cover screws.", "torque driver",
     "1 gear cover p15892; 4 cover screws p15893", 55, "20; 30"),
    (50, "Fit crank arm", "Slide the crank arm onto the input shaft and tighten the lock nut.", "socket wrench",
     "1 crank arm p15894; 1 lock nut p15895", 45, "40"),
    (60, "Snap handle grip", "Snap the handle grip onto the crank arm pin.", "grip press",
     "1 handle grip p15896", 20, "50"),
    (70, "Spin test", "Turn the crank ten turns on the spin test rig and check that it runs without binding.",
     "spin test rig", "", 90, "60"),
]

FRC2_PARAS = [
    "Clamp crank arm: clamp the folding crank arm in the crank fixture with the knuckle up. Tool: crank fixture. "
    "Part: 1 folding crank arm p15897 (base).",
    "Insert hinge pin: push the hinge pin through the fold knuckle. Tool: pin punch. Part: 1 hinge pin p15898. "
    "After: 1.",
    "Fit detent spring: set the detent spring into the knuckle bore behind the hinge pin. Tool: spring pliers. "
    "Part: 1 detent spring p15899. After: 2.",
    "Snap handle grip: snap the handle grip onto the handle pin of the arm. Tool: grip press. "
    "Part: 1 handle grip p15896. After: 1.",
    "Mount on reel hub: put the crank on the hub shaft and tighten the lock nut. Tool: torque driver. "
    "Part: 1 lock nut p15895. After: 3, 4.",
    "Fold test: fold and unfold the crank five times and check that the detent clicks each time. "
    "Tool: fold test gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet - geared reel crank GKR7"])
    ws.append([])
    for row in GKR7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 70, 16, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Folding reel crank FRC2 - assembly instruction", level=1)
    doc.add_paragraph("Note: check that the knuckle bore is free of chips before starting.")
    for text in FRC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind632"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "gkr7-routing.xlsx")
    make_docx(DOCS / "frc2-assembly.docx")
