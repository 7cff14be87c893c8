"""Generate the Word and Excel documents of the blind535 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qrh5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/lhp7-work-instruction.xlsx (openpyxl, title row and a step table, times in minutes).
The Markdown table (tlk3) and the CSV routing sheet (flc6, no predecessors: document order) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QRH5_PARAS = [
    "Fix clamp base: fix the clamp base in the plate fixture. Tool: plate fixture. "
    "Part: 1 clamp base p14272 (base).",
    "Insert locking jaw: slide the locking jaw into the slot of the base. Tool: jaw pliers. "
    "Part: 1 locking jaw p14273. After: 1.",
    "Fit knob spindle: put the wave washer on the knob spindle and thread the spindle through the base. "
    "Tool: torque driver. Part: 1 knob spindle p14274, 1 wave washer p14271. After: 1.",
    "Stake jaw stop: stake the stop lug at the end of the jaw slot so the jaw cannot slide out. "
    "Tool: pin punch. After: 2.",
    "Mount bubble level: glue the bubble level into the recess on the side of the base. "
    "Tool: adhesive dispenser. Part: 1 bubble level p14276. After: 3, 4.",
    "Attach release plate: slide the release plate into the jaw and tighten the two set screws. "
    "Tool: torque driver. Part: 1 release plate p14275, 2 M3 set screws p14266. After: 5.",
    "Function check: lock and release the plate five times and check it with the go/no-go gauge. "
    "Tool: go/no-go gauge. After: 6.",
]

LHP7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Mount base disc", "Clamp the base disc in the plate fixture", "plate fixture",
     "1 base disc p14277 (base)", 0.5, None),
    (2, "Press leveling ball", "Press the leveling ball into the socket of the base disc", "arbor press",
     "1 leveling ball p14278", 1.5, "1"),
    (3, "Fit bubble level", "Glue the bubble level into the rim of the disc", "adhesive dispenser",
     "1 bubble level p14276", 1, "1"),
    (4, "Tighten friction screw", "Put the wave washer under the friction screw and set the ball drag",
     "torque driver", "1 wave washer p14271", 2, "2"),
    (5, "Attach top plate", "Set the top plate on the ball and fix it with the two set screws", "torque driver",
     "1 top plate p14279; 2 M3 set screws p14266", 1.5, "3; 4"),
    (6, "Level check", "Check the level of the top plate at three tilt positions", "leveling gauge", None, 2.5, "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Quick release clamp QRH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the clamp jaw free of grease.")
    for text in QRH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind535"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "LHP7"
    ws["A1"] = "Work instruction: leveling head plate LHP7"
    for r, row in enumerate(LHP7_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "qrh5-assembly.docx")
    make_xlsx(DOCS / "lhp7-work-instruction.xlsx")
