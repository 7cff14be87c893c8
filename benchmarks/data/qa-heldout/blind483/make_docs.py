"""Generate the Word and Excel documents of the blind483 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ish3-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/sph8-routing.xlsx (openpyxl, a title, a note and a step table with op codes 10-80, times in minutes).
The Markdown table (scy4) and the prose text (sbc5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ISH3_PARAS = [
    "Clamp head body: clamp the inline head body in the post vise. Tool: post vise. "
    "Part: 1 inline head body p13412 (base).",
    "Press barrel nuts: press the two barrel nuts into the cross bore of the head. Tool: arbor press. "
    "Part: 2 barrel nuts p13401. After: 1.",
    "Grease yoke seat: brush assembly grease into the yoke seat on the head top. Tool: grease brush. "
    "Part: 1 assembly grease p13403. After: 1.",
    "Place clamp yoke: set the clamp yoke in the greased seat. Tool: rail gauge. "
    "Part: 1 clamp yoke p13413. After: 3.",
    "Fit rail cradles: lay the two rail cradles over the yoke at rail width. Tool: rail gauge. "
    "Part: 2 rail cradles p13414. After: 4.",
    "Drive titanium bolts: drive the two titanium bolts through the cradles into the barrel nuts. "
    "Tool: torque driver. Part: 2 titanium bolts p13415. After: 2, 5.",
    "Fit bolt caps: push a rubber cap over each bolt head. Tool: cap pusher. "
    "Part: 2 bolt caps p13416. After: 6.",
    "Visual check: check cradle alignment and bolt protrusion. Tool: inspection loupe. After: 7.",
]

SPH8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Predecessors"),
    (10, "Load head forging", "Place the setback head forging in the head nest", "head nest",
     "1 setback head forging p13406 (base)", 0.25, None),
    (20, "Press pivot bushings", "Press the two pivot bushings into the head eye", "arbor press",
     "2 pivot bushings p13407", 0.75, 10),
    (30, "Insert tilt pin", "Push the tilt pin through both bushings", "pin pusher",
     "1 tilt pin p13408", 0.5, 20),
    (40, "Fit micro-adjust screw", "Thread the micro-adjust screw into the rear boss", "hex key",
     "1 micro-adjust screw p13409", 1, 10),
    (50, "Mount clamp plates", "Set the upper and lower rail clamp plates on the tilt pin", "plate jig",
     "1 upper clamp plate p13410; 1 lower clamp plate p13411", 1.25, "30; 40"),
    (60, "Torque clamp bolts", "Drive the two clamp bolts and torque them to 8 Nm", "torque wrench",
     "2 M5 clamp bolts p13402", 1.5, 50),
    (70, "Laser mark", "Laser the setback value and the lot code on the head side", "laser marker",
     None, 0.5, 60),
    (80, "Final inspection", "Check the tilt range and the clamp plate gap", "tilt gauge", None, 2, 70),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Inline seatpost head ISH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the titanium bolts in their bag until step 6.")
    for text in ISH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind483"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Setback seatpost head SPH8 — routing sheet"
    ws["A2"] = "Revision B, 20 mm setback"
    for r, row in enumerate(SPH8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 50, 16, 48, 16, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ish3-assembly.docx")
    make_xlsx(DOCS / "sph8-routing.xlsx")
