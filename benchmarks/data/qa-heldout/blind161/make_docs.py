"""Generate the Word and Excel documents of the blind161 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psc8-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/alh3-routing.xlsx (openpyxl, title row and a step table with op codes 10-70, times in minutes).
The Markdown table (ybc4) and the numbered plain text (amb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSC8_PARAS = [
    "Mount carrier ring: clamp the carrier ring in the assembly fixture, seal side up. Tool: assembly fixture. "
    "Part: 1 carrier ring p9650 (base).",
    "Press lip seal: press the lip seal into the inner groove of the carrier ring. Tool: seal press. "
    "Part: 1 lip seal p9651. After: 1.",
    "Fit wear sleeve: press the wear sleeve onto the carrier spigot. Tool: hydraulic press. "
    "Part: 1 wear sleeve p9652. After: 1.",
    "Insert O-rings: roll the two O-rings into the outer grooves. Tool: seal pick. "
    "Part: 2 O-rings p9653. After: 1.",
    "Grease seal lips: wipe seal grease onto the lip seal and the wear sleeve by hand. "
    "Part: 1 seal grease p9654. After: 2, 3.",
    "Bolt clamp ring: fit the clamp ring and tighten the six screws in a star pattern. Tool: torque wrench. "
    "Part: 1 clamp ring p9655, 6 M8 screws p9656. After: 4, 5.",
    "Leak check: pressurise the seal chamber with air and watch the pressure decay. Tool: leak tester. After: 6.",
]

ALH3_TITLE = "Routing sheet: aviation warning light ALH3"
ALH3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Load base housing", "Set the base housing in the assembly fixture", "assembly fixture",
     "1 base housing p9670 (base)", 0.5, ""),
    (20, "Mount LED board", "Screw the LED board onto the housing bosses", "torque driver",
     "1 LED board p9671; 3 M4 screws p9672", 1.5, "10"),
    (30, "Connect power lead", "Crimp the power lead onto the board terminals", "crimp tool",
     "1 power lead p9673", 1, "10"),
    (40, "Fit dome gasket", "Lay the dome gasket into the housing groove", "seal pick",
     "1 dome gasket p9674", 0.5, "10"),
    (50, "Fit lens dome", "Put the lens dome on the gasket and drive in the four screws", "torque driver",
     "1 lens dome p9675; 4 M4 screws p9672", 2, "20; 40"),
    (60, "Seal cable gland", "Tighten the cable gland around the power lead", "spanner",
     "1 cable gland p9676", 1, "30"),
    (70, "Light function test", "Power the light and check flash rate and intensity", "light test rig",
     "", 2.5, "50; 60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pitch seal carrier PSC8 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep seals in their bags until the step that fits them.")
    for text in PSC8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind161"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "ALH3"
    ws.append([ALH3_TITLE])
    ws.append([])
    for row in ALH3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "psc8-assembly.docx")
    make_xlsx(DOCS / "alh3-routing.xlsx")
