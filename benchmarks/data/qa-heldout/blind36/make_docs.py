"""Write the two office documents of the blind36 held-out set into docs/ (needs openpyxl and python-docx).

    ../../../../.venv/bin/python make_docs.py

docs/tbh5_routing.xlsx   Excel routing workbook of the tow bar head TBH5: a merged title row, op codes
                         10-100, standard times in minutes (the unit in the header), preceding ops.
docs/cru6-assembly.docx  Word work instruction of the cargo roller unit CRU6: a heading, a note and
                         numbered paragraphs (Word list numbering), no table, no times, no predecessors.
The Markdown table (RCA7) and the CSV routing sheet (GLT3) in docs/ are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

TBH5_ROWS = [
    (10, "Clamp head casting", "Clamp the forged tow bar head in the fixture, jaw side up.",
     "head fixture", "1 head casting p4441 (base)", 0.5, None),
    (20, "Press swivel bushings", "Press both swivel bushings into the rear bores of the head.",
     "arbor press", "2 swivel bushings p4442", 1.5, "10"),
    (30, "Install swivel yoke", "Set the swivel yoke between the bushings and fit the swivel bolt.",
     "torque wrench", "1 swivel yoke p4443; 1 swivel bolt p4444", 2, "20"),
    (40, "Fit towing jaws", "Place the two towing jaws in the head and push the jaw pivot pin through.",
     "pin punch", "2 towing jaws p4445; 1 jaw pivot pin p4446", 1.5, "10"),
    (50, "Install jaw springs", "Compress the jaw springs and seat them behind the jaws.",
     "spring compressor", "2 compression springs p4447", 1, "40"),
    (60, "Mount locking handle", "Mount the locking handle on its pivot bolt and secure it with the lock nut.",
     "torque wrench", "1 locking handle p4448; 1 handle pivot bolt p4449; 1 lock nut p4450", 1.5, "50"),
    (70, "Insert shear pins", "Drive the two shear pins through the yoke and the head.",
     "pin punch", "2 shear pins p4451", 0.5, "30, 60"),
    (80, "Attach safety lanyard", "Clip the lanyard to the head and hang the quick-release pin on it.",
     None, "1 safety lanyard p4452; 1 quick-release pin p4453", 0.5, "70"),
    (90, "Grease pivots", "Screw in the grease nipples and grease the swivel and the jaw pivots.",
     "grease gun", "2 grease nipples p4454", 1, "70"),
    (100, "Load test", "Engage the test fitting and pull the head to the rated towing load.",
     "tow bar load tester", None, 3, "80, 90"),
]

CRU6_PARAS = [
    "Set roller frame: place the aluminium roller frame in the jig, drain holes down. Tool: roller frame jig. "
    "Part: 1 roller frame p4461.",
    "Press bearings: press a ball bearing into each end of the roller tube. Tool: arbor press. "
    "Part: 1 roller tube p4462, 2 ball bearings p4463.",
    "Insert axle: push the roller axle through the frame side walls and the roller tube. "
    "Part: 1 roller axle p4464.",
    "Fit end clips: snap an end clip into the groove at each end of the axle. Tool: circlip pliers. "
    "Part: 2 axle end clips p4465.",
    "Fit grease nipple: screw the grease nipple into the axle end. Tool: open-end spanner. "
    "Part: 1 grease nipple p4454.",
    "Attach mounting brackets: bolt the two mounting brackets to the underside of the frame. Tool: ratchet wrench. "
    "Part: 2 mounting brackets p4466, 4 hex bolts p4467, 4 lock nuts p4468.",
    "Spin check: spin the roller by hand and check that it turns freely without axial play.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Aircraft tow bar head TBH5 (ground support equipment, rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in TBH5_ROWS:
        ws.append(list(r))
    for col, width in (("B", 24), ("C", 70), ("D", 22), ("E", 60)):
        ws.column_dimensions[col].width = width
    wb.save(path)


def instruction(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cargo roller unit CRU6", level=1)
    doc.add_paragraph("Note: lower deck cargo system, roller tray station 4. Check bearings for free running before use.")
    for text in CRU6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind36"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "tbh5_routing.xlsx")
    instruction(DOCS / "cru6-assembly.docx")
