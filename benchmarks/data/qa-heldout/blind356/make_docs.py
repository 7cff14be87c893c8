"""Generate the Word and Excel documents of the blind356 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qcf2-assembly.docx (python-docx: heading, a note, numbered paragraphs, no times, no
predecessors, so the steps follow document order) and docs/tfl8-routing.xlsx (openpyxl: one sheet,
title and note rows above a routing table with op codes 10-70, times in seconds, preceding ops).
The Markdown table (wrj4) and the numbered plain-text instruction (wrr6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QCF2_PARAS = [
    "Mount tool plate: clamp the tool plate in the assembly fixture, coupling face up. Tool: assembly fixture. "
    "Part: 1 tool plate p11293 (base).",
    "Press locking ring: press the hardened locking ring into the centre bore of the plate. Tool: arbor press. "
    "Part: 1 locking ring p11294.",
    "Drive in dowel pin: tap the alignment dowel pin into its hole until it is flush. Tool: pin punch. "
    "Part: 1 dowel pin p11290.",
    "Fit signal module: fasten the electrical signal module to the side of the plate with four screws. "
    "Tool: hex key. Part: 1 signal module p11295, 4 M5 socket head screws p11285.",
    "Screw in air couplings: screw the two pneumatic pass-through couplings into the plate ports. "
    "Tool: open-end wrench. Part: 2 air couplings p11296.",
    "Lock check: couple the tool plate to the master test plate and check that the locking balls engage. "
    "Tool: master test plate.",
]

TFL8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp adapter plate", "Clamp the adapter plate in the flange vise.", "flange vise",
     "1 adapter plate p11288 (base)", 15, None),
    (20, "Press dowel pins", "Press the two dowel pins into the locating holes.", "arbor press",
     "2 dowel pins p11290", 40, "10"),
    (30, "Insert centring ring", "Fit the centring ring into the centre recess of the plate.", "ring mandrel",
     "1 centring ring p11289", 25, "10"),
    (40, "Lay in O-ring", "Lay the O-ring into the face groove around the centring ring.", "O-ring pick",
     "1 O-ring p11291", 20, "30"),
    (50, "Bolt on tool flange", "Set the ISO tool flange on the adapter and tighten the six screws crosswise.",
     "torque wrench", "1 ISO tool flange p11292; 6 M5 socket head screws p11285", 75, "20; 40"),
    (60, "Check face runout", "Turn the flange and read the face runout on the dial indicator.", "dial indicator",
     None, 60, "50"),
    (70, "Engrave serial number", "Laser-engrave the serial number on the flange rim.", "laser marker",
     None, 30, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Quick-change tool flange QCF2 — assembly instruction (tool side)", level=1)
    doc.add_paragraph("Note: keep the coupling face free of chips and grease.")
    for text in QCF2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind356"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: robot tool flange TFL8"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: torque the flange screws to 9 Nm."
    start = 4
    for r, row in enumerate(TFL8_ROWS, start=start):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for c in range(1, 8):
        ws.cell(row=start, column=c).font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind356"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "qcf2-assembly.docx")
    make_xlsx(DOCS / "tfl8-routing.xlsx")
