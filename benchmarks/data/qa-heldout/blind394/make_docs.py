"""Generate the Excel and Word documents of the blind394 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hqc6-routing.xlsx (openpyxl: title, note line, a step table with op codes 10-90, times in
seconds, preceding ops) and docs/mqc9-assembly.docx (python-docx: heading, note, numbered paragraphs,
no times, no predecessors, so the steps follow document order).
The Markdown table (xbp7) and the numbered plain-text instruction (hlp5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HQC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Load frame", "Place the coupler frame in the assembly fixture and clamp it.", "assembly fixture",
     "1 coupler frame p11928 (base)", 30, None),
    (20, "Press pivot bushings", "Press the four hardened bushings into the front hook and pivot bores.",
     "hydraulic bushing press", "4 hardened bushings p11921", 80, 10),
    (30, "Insert locking wedge", "Slide the locking wedge into its guide in the frame.", "soft-face mallet",
     "1 locking wedge p11929", 40, 10),
    (40, "Mount locking cylinder", "Set the locking cylinder between frame and wedge and fit the two cylinder pins.",
     "torque wrench", "1 locking cylinder p11930; 2 cylinder pins p11931", 120, 30),
    (50, "Fit safety latch", "Mount the spring-loaded safety latch on the rear hook.", "latch spring tool",
     "1 safety latch p11933", 55, 20),
    (60, "Connect hoses", "Connect both hydraulic hoses to the cylinder ports.", "open-end spanner",
     "2 hydraulic hoses p11932", 95, 40),
    (70, "Fit grease nipples", "Screw a grease nipple into each pivot point.", "torque wrench",
     "3 grease nipples p11924", 35, 20),
    (80, "Pressure test", "Pressurise the cylinder to 250 bar, cycle the wedge and check for leaks.",
     "hydraulic test bench", None, 210, "50; 60; 70"),
    (90, "Apply warning decal", "Stick the lock-check warning decal on the side of the frame.", "decal roller",
     "1 warning decal p11934", 15, 80),
]

MQC9_PARAS = [
    "Mount coupler body: clamp the coupler body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 coupler body p11935 (base).",
    "Fit hook jaw: set the movable hook jaw into the body guides. Tool: soft-face mallet. Part: 1 hook jaw p11936.",
    "Thread drive spindle: screw the drive spindle through the jaw nut into the body. Tool: spindle wrench. "
    "Part: 1 drive spindle p11937.",
    "Lock spindle: tighten the lock nut on the spindle end. Tool: torque wrench. Part: 1 lock nut p11926.",
    "Insert safety pin: push the safety pin through the jaw and the body and bend its tab over. Tool: pin punch. "
    "Part: 1 safety pin p11938.",
    "Grease jaw guides: screw in the two grease nipples and grease the jaw guides. Tool: grease gun. "
    "Part: 2 grease nipples p11924.",
    "Apply warning decal: stick the warning decal on the coupler body. Tool: decal roller. "
    "Part: 1 warning decal p11934.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Hydraulic quick coupler HQC6 — assembly routing"
    ws["A2"] = "Note: bleed the test bench line before op 80."
    for r, row in enumerate(HQC6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 70, 24, 44, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Mechanical quick coupler MQC9 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the spindle thread for burrs before assembly.")
    for text in MQC9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind394"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hqc6-routing.xlsx")
    make_docx(DOCS / "mqc9-assembly.docx")
