"""Generate the Word and Excel documents of the blind612 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/apr3-work-instruction.docx (python-docx: heading, a note paragraph, Word-numbered
work-instruction paragraphs, no times, predecessors as "After:") and docs/cbb5-routing.xlsx
(openpyxl: title and revision rows above a step table with op codes 10-80, Time (s), Preceding ops).
The Markdown table (lmb7) and the prose text (dar8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

APR3_PARAS = [
    "Mount aperture ring: clamp the aperture ring in the soft-jaw fixture with the f-number scale facing out. "
    "Tool: soft-jaw fixture. Part: 1 aperture ring p15552 (base).",
    "Grease click track: spread a thin film of damping grease along the click track. Tool: grease syringe. "
    "Part: 1 damping grease p15558. After: 1.",
    "Insert click ball: press the steel click ball into the detent bore. Tool: ball tweezers. "
    "Part: 1 click ball p15553. After: 1.",
    "Fit click spring: set the click spring on top of the ball so that it holds the ball in the bore. "
    "Tool: ball tweezers. Part: 1 click spring p15554. After: 3.",
    "Screw coupling fork: fasten the aperture coupling fork to the ring with the two grub screws. Tool: hex key. "
    "Part: 1 coupling fork p15556, 2 grub screws p15555. After: 2, 4.",
    "Check click stops: turn the ring through every stop from f/2 to f/22 and check the click force at each. "
    "Tool: click force gauge. After: 5.",
    "Fill index dot: fill the engraved index dot with white lacquer and let it flash off. Tool: lacquer pen. After: 6.",
]

CBB5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load mount ring", "Place the body mount ring in the ring nest, bayonet lugs up.", "ring nest",
     "1 body mount ring p15547 (base)", 15, ""),
    (20, "Insert leaf springs", "Slide the three bayonet leaf springs under the lugs.", "spring hook",
     "3 leaf springs p15550", 45, 10),
    (30, "Fit release button", "Push the lens release button through the side bore of the ring.", "button press",
     "1 release button p15548", 30, 10),
    (40, "Set button spring", "Put the return spring behind the release button.", "spring hook",
     "1 button spring p15549", 20, 30),
    (50, "Place contact board", "Lay the contact pin board on the inner shelf of the ring.", "ESD tweezers",
     "1 contact pin board p15551", 35, 10),
    (60, "Screw ring to front plate", "Set the ring on the camera front plate and drive in the six countersunk screws.",
     "torque driver", "6 M1.4 countersunk screws p15543", 50, "20; 40; 50"),
    (70, "Gauge flange depth", "Measure the flange focal depth from the ring face to the sensor plane.", "flange gauge",
     "", 60, 60),
    (80, "Test lens lock", "Mount the reference lens, turn it to the stop and check that the release button frees it.",
     "reference lens", "", 25, 70),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Click-stop aperture ring APR3 — work instruction", level=1)
    doc.add_paragraph("Note: keep the click balls in the covered tray; they roll away easily.")
    for text in APR3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind612"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl
    from openpyxl.styles import Font

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CBB5"
    ws["A1"] = "Routing: camera body bayonet CBB5"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Revision C"
    for r, row in enumerate(CBB5_ROWS, start=4):
        for c, val in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=(val if val != "" else None))
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 26, 70, 16, 34, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "apr3-work-instruction.docx")
    make_xlsx(DOCS / "cbb5-routing.xlsx")
