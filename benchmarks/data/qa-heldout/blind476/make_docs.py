"""Generate the Word and Excel documents of the blind476 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hfv2-assembly.docx (python-docx, heading, a note and Word-numbered paragraphs with
Tool/Part/After fields, no times) and docs/hrs3-routing.xlsx (openpyxl, a title row and a routing
table with op codes 10-80, times in minutes as numbers, a Predecessors column naming op codes).
The Markdown table (hwt4) and the prose text (fvc8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HFV2_PARAS = [
    "Mount valve body: clamp the valve body in the valve fixture. Tool: valve fixture. "
    "Part: 1 valve body p13293 (base).",
    "Insert valve stem: push the valve stem into the body guide. Tool: assembly tweezers. "
    "Part: 1 valve stem p13294. After: 1.",
    "Press seat washer: press the rubber seat washer into the valve seat. Tool: washer press. "
    "Part: 1 seat washer p13295. After: 1.",
    "Fit float arm: hook the float arm onto the stem and push the pivot pin through the body lugs. "
    "Tool: pin pusher. Part: 1 float arm p13296, 1 pivot pin p13297. After: 2, 3.",
    "Clip float: clip the float onto the free end of the float arm. Tool: assembly tweezers. "
    "Part: 1 float p13298. After: 4.",
    "Fit inlet O-rings: roll the two O-rings onto the inlet spigot. Tool: O-ring cone. "
    "Part: 2 O-rings p13287. After: 1.",
    "Function test: raise and lower the float on the float test rig and check that the valve shuts off. "
    "Tool: float test rig. After: 5, 6.",
]

HRS3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Predecessors"),
    (10, "Load reservoir body", "Set the reservoir body in the tank fixture, neck up.", "tank fixture",
     "1 reservoir body p13288 (base)", 0.25, None),
    (20, "Insert mist chimney", "Push the mist chimney through the centre opening of the body.", "chimney guide",
     "1 mist chimney p13289", 0.5, "10"),
    (30, "Weld chimney flange", "Weld the chimney flange to the reservoir floor.", "ultrasonic welder",
     None, 2, "20"),
    (40, "Clip mineral filter", "Clip the demineralisation filter into the filter pocket of the body.",
     "snap fixture", "1 demineralisation filter p13290", 0.5, "10"),
    (50, "Screw spring valve", "Screw the spring valve with its gasket into the neck insert.", "torque driver",
     "1 spring valve p13291; 1 cap gasket p13286", 0.75, "40"),
    (60, "Mount filler cap", "Screw the filler cap onto the reservoir neck.", "cap wrench",
     "1 filler cap p13285", 0.5, "30; 50"),
    (70, "Snap carry handle", "Snap the carry handle into the two side lugs.", "handle press",
     "1 carry handle p13283", 0.25, "60"),
    (80, "Leak test", "Fill the reservoir, turn it over and check the chimney weld and the cap for drips.",
     "leak test rig", None, 1.5, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Humidifier float valve HFV2 — assembly instruction", level=1)
    doc.add_paragraph("Note: all rubber parts must be dry before assembly.")
    for text in HFV2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind476"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Humidifier reservoir HRS3 — assembly routing"
    ws["A1"].font = Font(bold=True, size=14)
    for r, row in enumerate(HRS3_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for c in range(1, 8):
        ws.cell(row=3, column=c).font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 36, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind476"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hfv2-assembly.docx")
    make_xlsx(DOCS / "hrs3-routing.xlsx")
