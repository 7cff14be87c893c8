"""Generate the Excel and Word documents of the blind330 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ata8-routing.xlsx (openpyxl, title row, op codes 10-80, times in seconds as numbers,
branch after op 10 and join at op 60) and docs/tat4-assembly.docx (python-docx, heading and
Word-numbered paragraphs, no times, branch after 1 and join at 6).
The Markdown table (prh5) and the numbered plain-text instruction (pah6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ATA8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load arm tube", "Lay the anti-tip arm tube in the arm fixture, bent end to the left.", "arm fixture",
     "1 arm tube p10848 (base)", 15, ""),
    (20, "Ream pin bore", "Ream the bore for the spring clip button to size.", "hand reamer", "", 30, "10"),
    (30, "Insert spring clip", "Push the push-button spring clip into the tube until the button shows in the bore.",
     "clip pliers", "1 push-button spring clip p10857", 35, "20"),
    (40, "Fit mounting clamp", "Put the mounting clamp over the straight end of the tube.", "arm fixture",
     "1 mounting clamp p10853", 40, "10"),
    (50, "Tighten clamp bolts", "Fit two hex bolts with locknuts through the clamp and tighten them.", "torque wrench",
     "2 M6 hex bolts p10851; 2 M6 nylon locknuts p10850", 50, "40"),
    (60, "Mount anti-tip wheel", "Bolt the anti-tip wheel into the fork at the bent end.", "torque wrench",
     "1 anti-tip wheel p10849; 1 M6 hex bolt p10851; 1 M6 nylon locknut p10850", 45, "30; 50"),
    (70, "Fit end cap", "Tap the end cap into the open tube end.", "rubber mallet", "1 end cap p10854", 10, "60"),
    (80, "Load test", "Load the wheel with the test weight and check that the arm does not deflect.",
     "load test stand", "", 60, "70"),
]

TAT4_PARAS = [
    "Clamp outer sleeve: clamp the outer sleeve in the vise with soft jaws. Tool: soft-jaw vise. "
    "Part: 1 outer sleeve p10855 (base).",
    "Insert spring clip: press the push-button spring clip into the inner slide tube. Tool: clip pliers. "
    "Part: 1 push-button spring clip p10857, 1 inner slide tube p10856. After: 1.",
    "Slide in inner tube: guide the inner slide tube into the outer sleeve until the button clicks into the "
    "first hole. Tool: alignment mandrel. After: 2.",
    "Mount anti-tip roller: bolt the anti-tip roller to the end of the inner tube. Tool: torque wrench. "
    "Part: 1 anti-tip roller p10858, 1 M6 hex bolt p10851, 1 M6 nylon locknut p10850. After: 3.",
    "Fit end cap: tap the end cap onto the top of the outer sleeve. Tool: rubber mallet. "
    "Part: 1 end cap p10854. After: 1.",
    "Check adjustment: move the slide through every hole position and check the roller height at each. "
    "Tool: height gauge. After: 4, 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet — anti-tip arm ATA8"])
    ws.append([])
    for row in ATA8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 60, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Telescopic anti-tip arm TAT4 — assembly instruction", level=1)
    for text in TAT4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind330"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ata8-routing.xlsx")
    make_docx(DOCS / "tat4-assembly.docx")
