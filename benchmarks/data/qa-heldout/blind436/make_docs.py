"""Generate the Word and Excel documents of the blind436 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/swb6-assembly.docx (python-docx: heading, a note, numbered work-instruction paragraphs,
no times) and docs/ptw31-routing.xlsx (openpyxl: title rows and a routing table with op codes,
times in seconds, preceding ops). The Markdown table (sfc40) and the prose text (dlk5) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SWB6_PARAS = [
    "Clamp brake housing: clamp the brake housing in the brake fixture with the pedal lug up. "
    "Tool: brake fixture. Part: 1 brake housing p12632 (base).",
    "Insert locking pawl: slide the locking pawl into the slot of the housing. Tool: needle-nose pliers. "
    "Part: 1 locking pawl p12635. After: 1.",
    "Hook return spring: hook the return spring between the pawl and the housing post. Tool: spring hook. "
    "Part: 1 return spring p12634. After: 2.",
    "Mount brake pedal: set the brake pedal on the housing lug and drive the pivot pin through both. "
    "Tool: pin punch. Part: 1 brake pedal p12633, 1 pivot pin p12636. After: 1.",
    "Secure pivot pin: run the lock nut onto the end of the pivot pin and tighten it. Tool: torque wrench. "
    "Part: 1 M12 lock nut p12626. After: 4.",
    "Fasten cover plate: place the cover plate over pawl and spring and drive in the four screws. "
    "Tool: cordless screwdriver. Part: 1 cover plate p12637, 4 M6 screws p12638. After: 3, 5.",
    "Brake function test: step on the pedal and check that the pawl locks the swivel ring and releases again. "
    "Tool: brake tester. After: 6.",
]

PTW31_TITLE = "Routing sheet: polyurethane tread wheel PTW31"
PTW31_NOTE = "Tread bonded in line; hub from the die-casting cell."
PTW31_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load hub", "Load the cast wheel hub on the spindle of the bonding fixture.", "bonding fixture",
     "1 wheel hub p12628 (base)", 25, None),
    (20, "Apply primer", "Brush the bonding primer evenly around the hub rim.", "primer brush",
     "1 bonding primer p12630", 60, "10"),
    (30, "Press bearings", "Press the two wheel bearings into the hub bore from both sides.", "arbor press",
     "2 wheel bearings p12624", 70, "10"),
    (40, "Fit tread", "Stretch the polyurethane tread over the primed rim.", "tread expander",
     "1 polyurethane tread p12629", 45, "20"),
    (50, "Cure bond", "Cure the tread bond in the oven at 80 degrees.", "curing oven", None, 300, "40"),
    (60, "Grease bearings", "Fill the bearing gap with grease through the hub bore.", "grease gun", None, 30, "30"),
    (70, "Fit hub caps", "Tap the two hub caps onto the hub faces.", "rubber mallet", "2 hub caps p12631", 40,
     "50; 60"),
    (80, "Runout check", "Spin the wheel on the runout gauge and check the radial runout of the tread.",
     "runout gauge", None, 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Swivel brake SWB6 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the pawl for burrs before assembly.")
    for text in SWB6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind436"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "PTW31"
    ws["A1"] = PTW31_TITLE
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = PTW31_NOTE
    for r, row in enumerate(PTW31_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                cell = ws.cell(row=r, column=c, value=value)
                if r == 4:
                    cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 18, 62, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "swb6-assembly.docx")
    make_xlsx(DOCS / "ptw31-routing.xlsx")
