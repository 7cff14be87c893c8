"""Generate the Word and Excel documents of the blind129 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/frh6-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/rhg2-routing.xlsx (openpyxl, one sheet, title line above a step table with op codes 10-80,
times in seconds). The Markdown table (cfa9) and the numbered plain text (blv3) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FRH6_PARAS = [
    "Mount hinge bracket: clamp the hinge bracket in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 hinge bracket p1130 (base).",
    "Insert pivot bushings: press the two pivot bushings into the bracket eyes. Tool: arbor press. "
    "Part: 2 pivot bushings p1131. After: 1.",
    "Fit swing-away latch: set the latch and its return spring into the bracket slot. Tool: spring hook. "
    "Part: 1 swing-away latch p1132, 1 return spring p1133. After: 1.",
    "Grease pivot: grease the bores of the pivot bushings. Tool: grease gun. After: 2.",
    "Join footrest arm: set the footrest arm in the bracket, slide the hinge pin through and put the nylon "
    "washer on. Tool: alignment pin. Part: 1 footrest arm p1134, 1 hinge pin p1135, 1 nylon washer p1111. "
    "After: 3, 4.",
    "Tighten hinge nut: run the locknut onto the hinge pin and tighten it. Tool: torque wrench. "
    "Part: 1 M6 locknut p1110. After: 5.",
    "Attach footplate: screw the footplate to the arm with the four screws. Tool: cordless screwdriver. "
    "Part: 1 footplate p1136, 4 M5 screws p1137. After: 5.",
    "Swing test: swing the arm out and back ten times and check that the latch catches every time. "
    "Tool: latch gauge. After: 6, 7.",
]

RHG2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load handle tube", "Place the handle tube in the handle nest", "handle nest",
     "1 handle tube p1120 (base)", 15, ""),
    (20, "Press lever bushing", "Press the brake lever bushing into the tube bracket", "arbor press",
     "1 lever bushing p1121", 35, "10"),
    (30, "Slide on grip", "Blow the foam grip over the tube end with compressed air", "air nozzle",
     "1 foam grip p1122", 50, "10"),
    (40, "Fit brake handle", "Set the brake handle on the bushing and drive in the pivot pin", "pin punch",
     "1 brake handle p1123; 1 pivot pin p1124", 40, "20"),
    (50, "Route cable", "Thread the brake cable through the handle and into the tube", "cable threader",
     "1 brake cable p1125", 70, "40"),
    (60, "Fit end cap", "Knock the end cap into the open tube end behind the grip", "rubber mallet",
     "1 end cap p1126", 20, "30; 50"),
    (70, "Set cable tension", "Turn the barrel adjuster until the brake bites at half lever travel",
     "cable tension gauge", "1 barrel adjuster p1127", 60, "60"),
    (80, "Apply serial label", "Print the serial label and stick it under the grip", "label printer",
     "1 serial label p1128", 15, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Footrest hinge FRH6 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the bracket for burrs before clamping it.")
    for text in FRH6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind129"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "RHG2"
    ws.append(["Routing sheet: rollator handle RHG2"])
    ws.append([])
    for row in RHG2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "frh6-assembly.docx")
    make_xlsx(DOCS / "rhg2-routing.xlsx")
