"""Generate the Word and Excel documents of the blind445 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wcv4-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/dcv6-routing.xlsx (openpyxl, a title line above a step table with op codes, times in seconds).
The Markdown table (pmr2) and the numbered plain text (enr9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WCV4_PARAS = [
    "Clamp wafer body: clamp the wafer body in the valve fixture with the flow arrow up. Tool: valve fixture. "
    "Part: 1 wafer body p12777 (base).",
    "Insert hinge pin: press the hinge pin through the two body lugs. Tool: arbor press. "
    "Part: 1 hinge pin p12779. After: 1.",
    "Fit face O-rings: roll an O-ring into each face groove of the body. Tool: O-ring cone. "
    "Part: 2 body O-rings p12774. After: 1.",
    "Hang check disc: hang the check disc on the hinge pin and make sure it swings freely. Tool: disc gauge. "
    "Part: 1 check disc p12778. After: 2.",
    "Seat test: close the disc, pressurise the outlet side and check the seat for leakage. Tool: leak tester. "
    "After: 3, 4.",
    "Mark body: print the rating label and stick it on the body rim. Tool: label printer. "
    "Part: 1 rating label p12776. After: 5.",
]

DCV6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load valve body", "Clamp the valve body in the valve fixture, inlet down.", "valve fixture",
     "1 valve body p12771 (base)", 15, None),
    (20, "Insert upstream check", "Push the upstream check cartridge into the inlet bore until it clicks.",
     "cartridge pusher", "1 upstream check cartridge p12772", 40, "10"),
    (30, "Insert downstream check", "Push the downstream check cartridge into the outlet bore.",
     "cartridge pusher", "1 downstream check cartridge p12773", 45, "10"),
    (40, "Fit body O-rings", "Roll the two O-rings into the end grooves of the body.", "O-ring cone",
     "2 body O-rings p12774", 25, "20; 30"),
    (50, "Screw end connectors", "Screw both end connectors onto the body and torque them.", "torque wrench",
     "2 end connectors p12775", 55, "40"),
    (60, "Backflow leak test", "Pressurise the outlet side to 10 bar and check that no water passes to the inlet.",
     "leak tester", None, 90, "50"),
    (70, "Apply rating label", "Print the rating label and stick it on the body.", "label printer",
     "1 rating label p12776", 15, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Wafer check valve WCV4 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the sealing faces free of grease and dust.")
    for text in WCV4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind445"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "DCV6"
    ws.append(["Routing sheet: dual check valve DCV6"])
    ws.append([])
    for row in DCV6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 36, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "wcv4-assembly.docx")
    make_xlsx(DOCS / "dcv6-routing.xlsx")
