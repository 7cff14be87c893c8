"""Generate the Excel and Word documents of the blind522 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cpf2-routing.xlsx (openpyxl: title cell, a note cell, then a step table with op codes
10-80, `Time (s)` as numbers and `Preceding ops`) and docs/pnt7-assembly.docx (python-docx: heading
and numbered paragraphs, no times). The Markdown table (obc6) and the numbered plain-text
instruction (flb4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CPF2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load foot sole", "Place the foot sole in the sole nest", "sole nest", "1 foot sole p14050 (base)", 15, ""),
    (20, "Press hinge pin", "Press the hinge pin through the sole and the shank lugs", "pin press",
     "1 hinge pin p14051; 1 foot shank p14052", 30, "10"),
    (30, "Fit cord guides", "Clip the three cord guides into the grooves of the sole", "tweezers",
     "3 cord guides p14053", 40, "10"),
    (40, "Set leaf spring", "Hook the leaf spring between the shank and the sole", "spring hook",
     "1 leaf spring p14054", 25, "20"),
    (50, "Mount cord threader", "Screw the cord threader onto the front of the sole", "torque screwdriver",
     "1 cord threader p14055; 2 M2 screws p14046", 35, "30"),
    (60, "Attach snap-on adapter", "Attach the snap-on adapter to the top of the shank", "snap fixture",
     "1 snap-on adapter p14056", 20, "40; 50"),
    (70, "Swing check", "Check that the sole swings freely and springs back level", "hinge gauge", "", 30, "60"),
    (80, "Mark lot code", "Laser-mark the lot code on the side of the shank", "laser marker", "", 45, "70"),
]

PNT7_PARAS = [
    "Seat grooved sole: place the grooved sole in the sole nest, grooves down. Tool: sole nest. "
    "Part: 1 grooved sole p14057 (base).",
    "Press hinge pin: press the hinge pin through the sole and the shank lugs. Tool: pin press. "
    "Part: 1 hinge pin p14051, 1 foot shank p14052. After: 1.",
    "Polish grooves: polish the seven pintuck grooves on the underside of the sole. Tool: polishing wheel. After: 1.",
    "Set leaf spring: hook the leaf spring between the shank and the sole. Tool: spring hook. "
    "Part: 1 leaf spring p14054. After: 2.",
    "Attach snap-on adapter: push the snap-on adapter onto the top of the shank until it clicks. Tool: snap fixture. "
    "Part: 1 snap-on adapter p14056. After: 3, 4.",
    "Final inspection: inspect the grooves and the spring return under the magnifier. Tool: inspection magnifier. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: cording presser foot CPF2"
    ws["A2"] = "Snap-on foot for 5 mm cord; check the cord channel is clean before packing."
    for r, row in enumerate(CPF2_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pintuck presser foot PNT7 — assembly instruction", level=1)
    for text in PNT7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind522"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cpf2-routing.xlsx")
    make_docx(DOCS / "pnt7-assembly.docx")
