"""Generate the Word and Excel documents of the blind424 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hlh5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/fsc3-routing.xlsx (openpyxl, a title line and a step table with op codes, times in minutes).
The Markdown table (gls24) and the numbered plain-text process (pha9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HLH5_PARAS = [
    "Clamp hinge plate: clamp the cast hinge plate in the drill jig. Tool: drill jig. "
    "Part: 1 hinge plate p12431 (base).",
    "Ream pin bore: ream the pin bore of the hinge plate to size. Tool: hand reamer. After: 1.",
    "Fit felt washers: put one felt washer on each side of the knuckle. Tool: washer tweezers. "
    "Part: 2 felt washers p12432. After: 1.",
    "Press knuckle pin: press the knuckle pin through the knuckle and both felt washers. Tool: pin press. "
    "Part: 1 knuckle pin p12433. After: 2, 3.",
    "Attach lid flap: fix the lid flap to the hinge plate with four slotted screws. Tool: cordless driver. "
    "Part: 1 lid flap p12435, 4 slotted screws p12434. After: 4.",
    "Swing test: swing the lid flap through its full travel and check for binding. Tool: swing test fixture. "
    "After: 5.",
]

FSC3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Mount damper cylinder", "Place the damper cylinder in the assembly fixture.", "assembly fixture",
     "1 damper cylinder p12436 (base)", 0.5, ""),
    (20, "Insert piston rod", "Slide the piston rod with its seal into the damper cylinder.", "rod press",
     "1 piston rod p12437", 1.5, "10"),
    (30, "Crimp end cap", "Crimp the end cap onto the open end of the cylinder.", "crimping tool",
     "1 end cap p12438", 1, "20"),
    (40, "Prepare stay arm", "Set the stay arm in the second nest and put a felt washer on each pivot stud.",
     "washer tweezers", "1 stay arm p12439; 2 felt washers p12432", 0.5, "10"),
    (50, "Join arm and damper", "Snap the rod eye of the damper onto the stud of the stay arm.", "assembly fixture",
     "", 1, "30; 40"),
    (60, "Screw stay to fallboard", "Fix the mounting plate of the stay under the fallboard.", "torque screwdriver",
     "", 2, "50"),
    (70, "Closing speed test", "Release the fallboard from fully open and time how long it takes to close.",
     "stopwatch", "", 0.5, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Harpsichord lid hinge HLH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the felt washers dry and free of grease.")
    for text in HLH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind424"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Fallboard soft-close stay FSC3"
    for r, row in enumerate(FSC3_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind424"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hlh5-assembly.docx")
    make_xlsx(DOCS / "fsc3-routing.xlsx")
