"""Generate the Excel and Word documents of the blind472 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tlc2-routing.xlsx (openpyxl, a title row, a note row and a step table with op codes
10-80, times in seconds, a Preceding ops column) and docs/dcb7-assembly.docx (python-docx, a
heading and numbered paragraphs with After fields, no times). The Markdown table (dlc9) and the
prose text (kcb3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TLC2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load inner tube", "Lay the inner tube in the column fixture with the motor end to the right",
     "column fixture", "1 inner tube p13230 (base)", 25, None),
    (20, "Press guide bushings", "Press the two guide bushings into the open end of the inner tube",
     "arbor press", "2 guide bushings p13231", 40, "10"),
    (30, "Grease lead screw", "Grease the lead screw thread from end to end", "grease gun",
     "1 lead screw p13232", 35, "10"),
    (40, "Insert lead screw", "Thread the greased lead screw through the bushings into the nut",
     "spindle wrench", None, 50, "20; 30"),
    (50, "Mount motor", "Bolt the motor to the inner tube flange with two screws", "torque driver",
     "1 24 V DC motor p13221; 2 M6 screws p13220", 65, "40"),
    (60, "Route motor cable", "Plug in the motor cable and run it along the groove of the tube",
     "cable tie gun", "1 motor cable p13233", 30, "50"),
    (70, "Check spindle play", "Measure the axial play of the lead screw at the free end", "feeler gauge",
     None, 20, "40"),
    (80, "Load test", "Lift the rated load through the full stroke on the test rig", "column test rig",
     None, 120, "60; 70"),
]

DCB7_PARAS = [
    "Place housing base: lay the housing base in the box fixture, connector side towards you. "
    "Tool: box fixture. Part: 1 housing base p13234 (base).",
    "Mount power supply: press the power supply module onto its clip rails in the base. "
    "Tool: board press. Part: 1 power supply module p13236. After: 1.",
    "Fit main board: set the main PCB on the standoffs and snap it down. "
    "Tool: board press. Part: 1 main PCB p13235. After: 1.",
    "Crimp mains leads: crimp the ends of the mains cable and land them on the supply terminals. "
    "Tool: crimping tool. Part: 1 mains cable p13223. After: 2.",
    "Plug supply harness: plug the supply harness into the header of the main board. "
    "Tool: connector pliers. After: 3, 4.",
    "Close cover: put the housing cover on and drive in the four screws. "
    "Tool: torque driver. Part: 1 housing cover p13237, 4 ST3.5 screws p13222. After: 5.",
    "Apply rating label: print the rating label and stick it on the cover. Tool: label printer. After: 6.",
    "Hipot test: apply the high-voltage test between the mains pins and the housing. "
    "Tool: hipot tester. After: 7.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TLC2 routing"
    ws.append(["Routing sheet: inverted leg column TLC2"])
    ws.append(["Revision B. Two-stage column, motor at the foot. Line 2."])
    ws.append([])
    for row in TLC2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind472"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Dual-motor control box DCB7 — assembly instruction", level=1)
    doc.add_paragraph("Note: ESD-protected area; wear the wrist strap.")
    for text in DCB7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind472"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tlc2-routing.xlsx")
    make_docx(DOCS / "dcb7-assembly.docx")
