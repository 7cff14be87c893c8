"""Generate the Word and Excel documents of the blind477 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tvp8-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/wta2-routing.xlsx (openpyxl, title rows and a step table with op codes 10-80, times in minutes).
The Markdown table (wba6) and the prose text (tvs3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TVP8_PARAS = [
    "Clamp valve body: clamp the presta valve body in the collet fixture, thread up. Tool: collet fixture. "
    "Part: 1 presta valve body p13312 (base).",
    "Fit sealing O-rings: roll the two sealing O-rings into the grooves of the valve body. Tool: O-ring cone. "
    "Part: 2 sealing O-rings p13314. After: 1.",
    "Insert valve core: screw the presta valve core into the body and seat it. Tool: valve core tool. "
    "Part: 1 presta valve core p13313. After: 1.",
    "Leak test: pressurise the valve and hold it under water in the leak test tank, watching for bubbles. "
    "Tool: leak test tank. After: 2, 3.",
    "Fit rim nut: put the rim seal washer on the body and tighten the knurled rim nut over it. Tool: torque wrench. "
    "Part: 1 rim seal washer p13315, 1 knurled rim nut p13311. After: 4.",
    "Fit dust cap: screw the dust cap onto the valve tip. Tool: cap driver. Part: 1 dust cap p13309. After: 5.",
]

WTA2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Clamp axle tube", "Clamp the axle tube in the axle fixture", "axle fixture",
     "1 axle tube p13316 (base)", 0.5, None),
    (20, "Weld mounting brackets", "Tack and weld the two mounting brackets onto the tube", "MIG welder",
     "2 mounting brackets p13318", 4, "10"),
    (30, "Prime welds", "Spray zinc primer over the weld seams", "spray gun",
     "1 zinc primer p13319", 2, "20"),
    (40, "Press hub bearings", "Press two ball bearings into each of the two wheel hubs", "bearing press",
     "2 wheel hubs p13301; 4 ball bearings p13302", 2.5, "10"),
    (50, "Grease hubs", "Fill both hubs with bearing grease", "grease gun", None, 1, "40"),
    (60, "Mount hubs on tube", "Slide a spacer tube and a hub onto each end of the axle tube", "rubber mallet",
     "2 spacer tubes p13303", 1.5, "30; 50"),
    (70, "Tighten axle nuts", "Tighten an axle nut on each end and lock it with a cotter pin", "torque wrench",
     "2 axle nuts p13304; 2 cotter pins p13305", 1.25, "60"),
    (80, "Press on hub caps", "Press a hub cap over each axle end", "rubber mallet",
     "2 hub caps p13317", 0.5, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Presta tyre valve TVP8 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the O-ring lot number before starting a batch.")
    for text in TVP8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind477"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: twin-wheel wheelbarrow axle WTA2"])
    ws.append([])
    for row in WTA2_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind477"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tvp8-assembly.docx")
    make_xlsx(DOCS / "wta2-routing.xlsx")
