"""Generate the Word and Excel documents of the blind661 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/ycp7-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/nhg6-work-instruction.xlsx (openpyxl, one sheet with a
title row and a step table, times in minutes, predecessors in an After column).
The Markdown table (yct3) and the CSV routing sheet (nhg2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

YCP7_PARAS = [
    "Mount caliper body: set the caliper body in the caliper fixture. Tool: caliper fixture. "
    "Part: 1 caliper body p16367 (base).",
    "Insert spring stack: stack the eight disc springs in the spring bore. Tool: spring compressor. "
    "Part: 8 disc springs p16368.",
    "Press piston seal: press the piston seal into the groove of the bore. Tool: seal press. "
    "Part: 1 piston seal p16361.",
    "Mount brake pads: push the two brake pads onto the guide pins. Tool: pad jig. "
    "Part: 2 brake pads p16364, 2 guide pins p16365.",
    "Bolt end cover: fit the end cover and tighten the four caliper bolts. Tool: torque wrench. "
    "Part: 1 end cover p16369, 4 M20 caliper bolts p16366.",
    "Holding torque test: clamp the test disc and measure the holding torque of the springs. "
    "Tool: friction test bench.",
]

NHG6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Load fixed leaf", "Clamp the fixed hinge leaf in the hinge fixture", "hinge fixture",
     "1 fixed hinge leaf p16370 (base)", 0.5, None),
    (2, "Press bushings", "Press the two bronze bushings into the knuckles", "bushing press",
     "2 bronze bushings p16371", 1, "1"),
    (3, "Fit rotary damper", "Fit the rotary damper on the lower knuckle end", "hex key",
     "1 rotary damper p16379", 1.5, "1"),
    (4, "Insert hinge pin", "Drive the hinge pin through the knuckles and the damper", "pin press",
     "1 hinge pin p16374", 1, "2; 3"),
    (5, "Fit retaining ring", "Snap the retaining ring into the pin groove", "circlip pliers",
     "1 retaining ring p16375", 0.5, "4"),
    (6, "Mount hold-open latch", "Bolt the hold-open latch to the fixed leaf", "torque wrench",
     "1 hold-open latch p16378; 4 M10 bolts p16377", 2, "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Passive yaw brake caliper YCP7 — assembly instruction", level=1)
    doc.add_paragraph("Note: the disc springs are preloaded; wear safety glasses at this station.")
    for text in YCP7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind661"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "NHG6"
    ws.append(["Work instruction: nacelle roof hatch hinge NHG6"])
    ws.append([])
    for row in NHG6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ycp7-assembly.docx")
    make_xlsx(DOCS / "nhg6-work-instruction.xlsx")
