"""Write the binary documents of the blind14 held-out set into docs/ (run from anywhere).

    .venv/bin/python benchmarks/data/qa-heldout/blind14/make_docs.py

docs/dbk2_routing.xlsx (openpyxl: a title row, a blank row, one step table with Op codes 10-100,
Time (s) and Predecessors naming codes; a second sheet with notes only) and
docs/cpd5-work-instruction.docx (python-docx: a heading, a note paragraph and numbered paragraphs in
Word's list numbering, no times, no predecessors). The Markdown and CSV documents are written by hand.
"""

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

DBK2_HEADER = ["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"]
DBK2_ROWS = [
    (10, "Clamp caliper body", "Clamp the caliper body in the fixture with the piston bores facing up",
     "caliper fixture", "1 caliper body p3240 (base)", 20, None),
    (20, "Fit piston seals", "Lay the square-section seals into the grooves of both bores",
     "seal pick", "2 piston seals p3241 (assembly)", 60, "10"),
    (30, "Insert pistons", "Press the two ceramic pistons squarely into the bores",
     "piston press", "2 ceramic pistons p3242 (assembly)", 45, "20"),
    (40, "Install bleed nipple", "Screw the bleed nipple into its port and push on the dust cap",
     "box wrench", "1 bleed nipple p3243 (assembly); 1 dust cap p3244 (assembly)", 30, "10"),
    (50, "Fit banjo fitting", "Fit the banjo bolt with a copper washer on each side to the hose port",
     "torque wrench", "1 banjo bolt p3245 (assembly); 2 copper washers p3246 (assembly)", 50, "10"),
    (60, "Insert brake pads", "Slide the pad pair with the spreader spring into the caliper",
     None, "2 brake pads p3247 (assembly); 1 pad spring p3248 (assembly)", 40, "30"),
    (70, "Secure pad pin", "Push the pad retaining pin through the pads and fit the snap clip",
     "needle-nose pliers", "1 pad pin p3249 (assembly); 1 snap clip p3250 (assembly)", 25, "60"),
    (80, "Fill and bleed", "Connect the bleed kit, fill the system and bleed the caliper until no bubbles remain",
     "bleed kit", None, 240, "40, 50, 70"),
    (90, "Mount adapter", "Bolt the post-mount adapter to the caliper with the two mounting bolts",
     "torx driver", "1 post-mount adapter p3252 (assembly); 2 mounting bolts p3253 (assembly)", 35, "10"),
    (100, "Leak and pressure test", "Actuate the lever on the test rig, hold it and check for leaks and piston return",
     "brake test rig", None, 90, "80, 90"),
]

CPD5_STEPS = [
    "Prepare spindle: clamp the pedal spindle in the soft jaws, thread end down. "
    "Tool: spindle vise. Part: 1 pedal spindle p3260 (base).",
    "Press inner bearing: press a cartridge bearing onto the spindle shoulder. "
    "Tool: bearing press. Part: 1 cartridge bearing p3224 (assembly).",
    "Fit needle bearing: press the needle bearing into the outboard end of the pedal body. "
    "Tool: bearing press. Part: 1 needle bearing p3261 (assembly).",
    "Install pedal body: slide the pedal body over the spindle and both bearings. "
    "Tool: assembly sleeve. Part: 1 pedal body p3262 (assembly).",
    "Tighten lock nut: put the washer on the spindle end and run the lock nut down. "
    "Tool: socket wrench. Part: 1 washer p3264 (assembly), 1 lock nut p3263 (assembly).",
    "Fit retention springs: hook the two retention springs behind the rear binding plate and push the axle pin through. "
    "Tool: spring compressor. Part: 2 retention springs p3265 (assembly), 1 rear binding plate p3266 (assembly), "
    "1 axle pin p3267 (assembly).",
    "Close body cap: screw the body cap with its O-ring into the pedal body. "
    "Tool: cap tool. Part: 1 body cap p3268 (assembly), 1 O-ring p3269 (assembly).",
    "Tension check: set the release tension screw and check engagement and release with a test cleat. "
    "Tool: test cleat. Part: 1 tension screw p3270 (assembly).",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Hydraulic disc brake DBK2"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(DBK2_HEADER)
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in DBK2_ROWS:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 24
    ws.column_dimensions["C"].width = 80
    ws.column_dimensions["D"].width = 20
    ws.column_dimensions["E"].width = 60
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Keep the brake pads and the rotor side of the caliper clean."
    wb.save(str(path))


def document(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: clipless pedal CPD5", level=1)
    doc.add_paragraph("Note: clean the spindle threads before assembly.")
    for text in CPD5_STEPS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind14"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "dbk2_routing.xlsx")
    document(DOCS / "cpd5-work-instruction.docx")
