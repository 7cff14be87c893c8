"""Generate the Excel and Word documents of the blind577 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pbc6-routing.xlsx (openpyxl, a title row, a note row and an operation-code step table,
times in seconds) and docs/rbc3-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (wlt4) and the numbered plain text (rwl2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PBC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cassette profile", "Lay the cassette profile in the cassette jig", "cassette jig",
     "1 cassette profile p14970 (base)", 20, ""),
    (20, "Insert pleated fabric", "Feed the pleated fabric pack into the profile channel", "fabric loading bar",
     "1 pleated fabric p14971", 75, "10"),
    (30, "Thread tension cords", "Thread the two tension cords through the holes in the pleats", "threading needle",
     "", 90, "20"),
    (40, "Press end caps", "Press an end cap onto each end of the profile", "hand press",
     "2 end caps p14972", 45, "10"),
    (50, "Fit cord tensioners", "Clip the cord tensioners into the end caps and hook the cords on", "tensioner pliers",
     "2 cord tensioners p14973", 60, "30; 40"),
    (60, "Mount pull bar", "Slide the pull bar onto the free edge of the fabric", "cassette jig",
     "1 pull bar p14974", 35, "50"),
    (70, "Snap mounting clips", "Snap the four mounting clips onto the back of the profile", "snap fixture",
     "4 mounting clips p14975", 30, "40"),
    (80, "Cycle test", "Draw the blind down and up five times and check the cord tension", "blind test rig",
     "", 120, "60; 70"),
]

RBC3_PARAS = [
    "Clamp cassette housing: clamp the cassette housing in the cassette jig. Tool: cassette jig. "
    "Part: 1 cassette housing p14976 (base).",
    "Insert return spring: push the return spring into the roller tube. Tool: spring winder. "
    "Part: 1 return spring p14978, 1 roller tube p14977. After: 1.",
    "Tape fabric to tube: stick the blackout fabric onto the roller tube with its adhesive strip and roll it up. "
    "Tool: fabric winding table. Part: 1 blackout fabric p14979. After: 2.",
    "Press end caps: press the two end caps into the ends of the housing. Tool: hand press. "
    "Part: 2 end caps p14972. After: 1.",
    "Seat roller in housing: lay the wound roller in the housing and engage it in the end caps. "
    "Tool: cassette jig. After: 3, 4.",
    "Pre-tension spring: wind the return spring six turns with the tensioning key. Tool: spring winder. After: 5.",
    "Fix mounting clips: put the two mounting clips on the back of the housing and secure each with one screw. "
    "Tool: torque driver. Part: 2 mounting clips p14975, 2 M4 screws p14964. After: 4.",
    "Roll test: pull the blind down fully and let it roll back on its own. Tool: blind test rig. After: 6, 7.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PBC6"
    ws.append(["Routing sheet: pleated blind cassette PBC6"])
    ws.append(["Top-down/bottom-up pleated blind for camper van windows, 60 cm width."])
    ws.append([])
    for row in PBC6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 34, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Roller blind cassette RBC3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the blackout fabric off the floor.")
    for text in RBC3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind577"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pbc6-routing.xlsx")
    make_docx(DOCS / "rbc3-assembly.docx")
