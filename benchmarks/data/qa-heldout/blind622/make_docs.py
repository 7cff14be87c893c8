"""Generate the Excel and Word documents of the blind622 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clb4-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-80, times in seconds, preceding ops) and docs/slc8-assembly.docx (python-docx: a heading, a
note paragraph and numbered work-instruction paragraphs, no times). The Markdown table (rpl6)
and the prose steps (rrh5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLB4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load caster fork", "Place the caster fork in the brake fixture, stem up.", "brake fixture",
     "1 caster fork p15727 (base)", 15, ""),
    (20, "Press wheel axle", "Press the wheel axle through the fork and the tread wheel.", "arbor press",
     "1 wheel axle p15728; 1 tread wheel p15729", 45, "10"),
    (30, "Insert brake cam", "Slide the brake cam onto the hex shaft in the stem.", "cam mandrel",
     "1 brake cam p15730", 30, "10"),
    (40, "Grease cam track", "Apply a thin bead of grease on the cam track.", "grease gun",
     "1 brake grease p15731", 20, "30"),
    (50, "Fit brake shoe", "Set the brake shoe under the cam so that it rests on the tread.", "needle-nose pliers",
     "1 brake shoe p15732", 35, "20; 40"),
    (60, "Fit retaining ring", "Snap the retaining ring into the stem groove above the cam.", "circlip pliers",
     "1 retaining ring p15733", 25, "50"),
    (70, "Tighten stem nut", "Tighten the stem nut to the specified torque.", "torque driver",
     "1 stem nut p15734", 40, "60"),
    (80, "Brake test", "Lock the brake and push the wheel; it must not turn.", "brake test rig",
     "", 60, "70"),
]

SLC8_PARAS = [
    "Clamp swivel housing: clamp the swivel housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 swivel housing p15735 (base).",
    "Grease swivel race: grease the ball race of the swivel housing. Tool: grease gun. "
    "Part: 1 brake grease p15731. After: 1.",
    "Insert locking pin: drive the locking pin into the side bore of the housing. Tool: pin punch. "
    "Part: 1 locking pin p15736. After: 1.",
    "Fit pin spring: hook the pin spring onto the end of the locking pin. Tool: spring hook. "
    "Part: 1 pin spring p15737. After: 3.",
    "Fit retaining ring: snap the retaining ring into the groove of the swivel stem. Tool: circlip pliers. "
    "Part: 1 retaining ring p15733. After: 2, 4.",
    "Mount steer pedal: set the steer pedal on the housing and drive in the two screws. Tool: torque driver. "
    "Part: 1 steer pedal p15738, 2 M5 button-head screws p15725. After: 5.",
    "Swivel lock check: step on the pedal and check that the caster does not swivel. Tool: swivel check gauge. "
    "After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Central-lock caster brake CLB4"])
    ws.append(["Revision C. Brake for the 125 mm bed caster, worked at the caster cell."])
    ws.append([])
    for row in CLB4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 58, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Steer-lock caster SLC8 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the grease gun on the caster cell rack after use.")
    for text in SLC8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind622"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "clb4-routing.xlsx")
    make_docx(DOCS / "slc8-assembly.docx")
