"""Generate the Word and Excel documents of the blind351 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/adv2-assembly.docx (python-docx: heading, a note and numbered paragraphs, no times,
no predecessors, so document order) and docs/wtv9-routing.xlsx (openpyxl: a title and a revision
line above a step table with op codes 10-80, times in seconds, preceding ops).
The Markdown table (sis4) and the prose text (rfv3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ADV2_PARAS = [
    "Place valve body: set the anti-drip valve body in the valve fixture, spigot up. Tool: valve fixture. "
    "Part: 1 anti-drip valve body p11214 (base).",
    "Fit O-ring: roll the O-ring onto the body spigot. Tool: O-ring cone. Part: 1 silicone O-ring p11209.",
    "Insert bimetal disc: drop the bimetal disc into the body seat, dished side down. Tool: tweezers. "
    "Part: 1 bimetal disc p11215.",
    "Insert plunger: push the drip-stop plunger through the centre hole of the disc. Tool: tweezers. "
    "Part: 1 drip-stop plunger p11216.",
    "Screw on retaining cap: screw the retaining cap onto the body hand-tight, then to torque. "
    "Tool: torque screwdriver. Part: 1 retaining cap p11217.",
    "Function check: heat the valve on the hot plate and check that the plunger lifts off the seat. "
    "Tool: hot plate.",
]

WTV9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Load valve housing", "Place the valve housing in the valve fixture.", "valve fixture",
     "1 valve housing p11207 (base)", 15, ""),
    (20, "Insert valve stem", "Push the valve stem through the housing bore.", "valve fixture",
     "1 valve stem p11208", 25, "10"),
    (30, "Fit stem O-rings", "Roll the two O-rings into the grooves of the stem.", "O-ring cone",
     "2 silicone O-rings p11209", 30, "20"),
    (40, "Insert return spring", "Drop the return spring into the housing pocket.", "spring hook",
     "1 return spring p11210", 20, "10"),
    (50, "Press valve seat", "Press the valve seat into the housing outlet until it bottoms.", "hydraulic press",
     "1 valve seat p11211", 35, "40"),
    (60, "Mount valve cap", "Put the cap over stem and spring and drive in the two screws.", "torque screwdriver",
     "1 valve cap p11212; 2 M3 screws p11204", 45, "30; 50"),
    (70, "Snap on tank filter", "Snap the mesh filter onto the inlet of the housing.", "snap fixture",
     "1 tank filter p11213", 10, "60"),
    (80, "Leak test", "Pressurise the valve with air at 0.5 bar and read the leak rate.", "leak tester",
     "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Anti-drip valve ADV2 — assembly instruction", level=1)
    doc.add_paragraph("Note: all parts must be free of limescale residue.")
    for text in ADV2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind351"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl
    from openpyxl.styles import Font

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Work instruction: water tank valve WTV9"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Revision C. Valve between the water tank and the steam chamber."
    for r, row in enumerate(WTV9_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 13, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind351"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "adv2-assembly.docx")
    make_xlsx(DOCS / "wtv9-routing.xlsx")
