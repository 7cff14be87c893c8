"""Generate the Excel and Word documents of the blind358 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/prx3-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes 10-80,
times in seconds, a Preceding ops column) and docs/ceb7-assembly.docx (python-docx: a heading, a note
paragraph and numbered work-instruction paragraphs with After fields, no times).
The Markdown table (rgc5) and the numbered plain-text instruction (hpr4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PRX3_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PRX3_ROWS = [
    (10, "Clamp rod blank", "Clamp the piston rod blank in the rod vice, spigot thread up.", "rod vice",
     "1 piston rod blank p11327 (base)", 15, None),
    (20, "Mount piston", "Press the piston onto the rod spigot against the shoulder.", "arbor press",
     "1 piston p11328", 35, 10),
    (30, "Fit magnet ring", "Snap the magnet ring into the centre groove of the piston.", "ring expander",
     "1 magnet ring p11330", 25, 20),
    (40, "Tighten piston nut", "Put a drop of thread locker on the spigot and tighten the M10 nut.",
     "torque wrench", "1 M10 hex nut p11331; 1 thread locker p11333", 50, 20),
    (50, "Fit guide bands", "Wrap the two guide bands into the band grooves either side of the magnet.",
     "band pliers", "2 guide bands p11329", 40, "30; 40"),
    (60, "Screw on rod eye", "Screw the rod eye onto the outer rod thread until it bottoms.", "torque wrench",
     "1 rod eye p11332", 45, 10),
    (70, "Check runout", "Turn the rod in V-blocks and read the runout at the rod eye.", "dial gauge",
     "", 60, "50; 60"),
    (80, "Laser mark", "Laser the batch code on the flat of the rod eye.", "laser marker", "", 20, 70),
]

CEB7_PARAS = [
    "Fix rear cap housing: clamp the rear cap housing in the cap fixture, cushion bore facing up. "
    "Tool: cap fixture. Part: 1 rear cap housing p11334 (base).",
    "Insert cushion seal: press the cushion seal into the cushion bore until it snaps in. Tool: arbor press. "
    "Part: 1 cushion seal p11335. After: 1.",
    "Screw in cushioning needle: screw the cushioning needle with its O-ring into the side port. "
    "Tool: hex key. Part: 1 cushioning needle p11336, 1 needle O-ring p11325. After: 1.",
    "Fit tube O-ring: roll the O-ring into the spigot groove of the housing. Tool: O-ring cone. "
    "Part: 1 O-ring 12x2 p11322. After: 2.",
    "Fit tie-rod studs: screw the four tie-rod studs into the corners of the housing. Tool: torque wrench. "
    "Part: 4 tie-rod studs p11326. After: 3, 4.",
    "Cushion leak test: pressurise the cushion chamber and check for leakage at the needle. Tool: leak tester. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PRX3 routing"
    ws.append(["Routing sheet: rod-eye piston rod PRX3"])
    ws.append(["Rod cell 2. Handle chromed rods with gloves only."])
    ws.append([])
    ws.append(list(PRX3_HEADER))
    for row in PRX3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 66, 16, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cushioned rear end cap CEB7 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the cushion bore for burrs before you start.")
    for text in CEB7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind358"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "prx3-routing.xlsx")
    make_docx(DOCS / "ceb7-assembly.docx")
