"""Generate the Word and Excel documents of the blind418 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/twh2-assembly.docx (python-docx: a heading, a note and Word-numbered paragraphs; no
times) and docs/gmh9-routing.xlsx (openpyxl: one sheet, a title row, a step table with op codes
10-60 and times in minutes). The Markdown table (pnh5) and the prose text (cpl8) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TWH2_PARAS = [
    "Mount head housing: clamp the head housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 head housing p12332 (base).",
    "Press pan bearing: press the pan bearing into the bottom of the housing. Tool: arbor press. "
    "Part: 1 pan bearing p12333. After: 1.",
    "Press tilt axle: press the tilt axle through both housing cheeks. Tool: arbor press. "
    "Part: 1 tilt axle p12334. After: 1.",
    "Screw on pan handle: screw the pan handle onto the end of the tilt axle and tighten it. Tool: torque wrench. "
    "Part: 1 pan handle p12335. After: 3.",
    "Glue bubble level: dose adhesive in the top pocket and press the bubble level in. Tool: dispensing gun. "
    "Part: 1 bubble level p12323. After: 2.",
    "Bolt camera platform: bolt the camera platform onto the housing with the four cap screws. Tool: torque wrench. "
    "Part: 1 camera platform p12336, 4 M5 cap screws p12325. After: 4, 5.",
    "Fit rail clamp: slide the rail clamp onto the platform and tighten its knob. Tool: hex key. "
    "Part: 1 rail clamp p12326. After: 6.",
    "Friction check: move the head on all three axes and check the friction at each lock. Tool: friction tester. "
    "After: 7.",
]

GMH9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"),
    (10, "Clamp base arm", "Clamp the base arm upright in the assembly fixture", "assembly fixture",
     "1 base arm p12337 (base)", 0.5, None),
    (20, "Press swing bearings", "Press both swing bearings into the arm head", "arbor press",
     "2 swing bearings p12338", 1, "10"),
    (30, "Bolt swing arm", "Bolt the swing arm to the bearings with the four cap screws", "torque wrench",
     "1 swing arm p12339; 4 M5 cap screws p12325", 1.5, "20"),
    (40, "Fit rail clamp", "Slide the rail clamp onto the base arm foot and tighten its knob", "hex key",
     "1 rail clamp p12326", 0.75, "10"),
    (50, "Drive stop screws", "Drive the two safety stop screws into the clamp jaws", "torque screwdriver",
     "2 safety stop screws p12331", 0.5, "40"),
    (60, "Balance check", "Load the test weight and check that the arm stays put at any angle", "balance gauge",
     None, 2, "30; 50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Three-way head TWH2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the bearings in their bags until they are pressed in.")
    for text in TWH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind418"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "GMH9"
    ws["A1"] = "Routing sheet: gimbal head GMH9"
    for r, row in enumerate(GMH9_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "twh2-assembly.docx")
    make_xlsx(DOCS / "gmh9-routing.xlsx")
