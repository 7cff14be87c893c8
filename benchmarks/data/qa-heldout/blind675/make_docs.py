"""Generate the Word and Excel documents of the blind675 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bsc27-bail-spring-cartridge.xlsx (openpyxl: title row, note row, blank row, step table with
op codes 10-80, times in seconds as numbers, a Preceding ops column) and docs/rdq5-rear-drag-knob.docx
(python-docx: heading, note paragraph, Word-numbered paragraphs with Tool: / Part:, no times, no
predecessors, so the steps follow document order).
The Markdown table (fkn9) and the prose text file (brs14) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BSC27_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cartridge housing", "Place the cartridge housing in the cartridge nest, open side up.",
     "cartridge nest", "1 cartridge housing p16608 (base)", 15, None),
    (20, "Wind torsion spring", "Wind the bail torsion spring on the mandrel to two turns of preload.",
     "spring winding mandrel", "1 bail torsion spring p16609", 35, "10"),
    (30, "Seat spring in housing", "Transfer the wound spring into the housing and hook its short leg behind the stop.",
     "spring hook", None, 40, "20"),
    (40, "Press plunger bushing", "Press the plunger bushing into the side bore of the housing.",
     "arbor press", "1 plunger bushing p16610", 25, "10"),
    (50, "Insert bail plunger", "Insert the plunger spring and then the bail plunger into the bushing.",
     "spring tweezers", "1 plunger spring p16612; 1 bail plunger p16611", 30, "40"),
    (60, "Grease spring cavity", "Fill the spring cavity with a bead of reel grease.",
     "grease syringe", "1 reel grease p16602", 20, "30; 50"),
    (70, "Close cover", "Put the cartridge cover on and drive in the two screws.",
     "torque driver", "1 cartridge cover p16613; 2 M2 screws p16614", 45, "60"),
    (80, "Snap test", "Cycle the plunger on the trip gauge and check the snap-over force.",
     "bail trip gauge", None, 60, "70"),
]

RDQ5_PARAS = [
    "Mount rear knob body: place the rear knob body in the knob fixture, bore up. Tool: knob fixture. "
    "Part: 1 rear knob body p16615 (base).",
    "Insert drag spring: set the drag coil spring into the bottom of the bore. Tool: spring tweezers. "
    "Part: 1 drag coil spring p16616.",
    "Stack drag washers: stack two felt washers and two keyed steel washers on the spring, felt first. "
    "Tool: washer tweezers. Part: 2 felt drag washers p16601, 2 keyed steel washers p16603.",
    "Thread adjustment screw: turn the adjustment screw into the knob body until it touches the stack. "
    "Tool: hex key. Part: 1 adjustment screw p16617.",
    "Fit knob cap: set the knob cap over the screw head and fasten it with one M2 screw. Tool: torque driver. "
    "Part: 1 knob cap p16618, 1 M2 screw p16614.",
    "Click and torque test: turn the knob through its full range, count the clicks and read the drag torque. "
    "Tool: drag torque tester.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "BSC27"
    ws["A1"] = "Routing sheet: bail spring cartridge BSC27"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: check the torsion spring lot against the drawing before winding."
    for r, row in enumerate(BSC27_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
        if r == 4:
            for c in range(1, len(row) + 1):
                ws.cell(row=r, column=c).font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 26, 70, 24, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rear drag knob RDQ5 — work instruction", level=1)
    doc.add_paragraph("Note: use only the felt washers from the sealed bag.")
    for text in RDQ5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind675"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bsc27-bail-spring-cartridge.xlsx")
    make_docx(DOCS / "rdq5-rear-drag-knob.docx")
