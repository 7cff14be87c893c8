"""Generate the Word and Excel documents of the blind390 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crl18-assembly.docx (python-docx: heading, a note, numbered paragraphs, no times, no
predecessors, so the steps follow document order) and docs/ssh74-routing.xlsx (openpyxl: a title
row, a note row, one step table with op codes 10-70, times in minutes, predecessors by op code).
The Markdown table (csl37) and the numbered plain-text list (fsh62) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRL18_PARAS = [
    "Mount base plate: clamp the lock base plate in the lock fixture. Tool: lock fixture. "
    "Part: 1 base plate p11848 (base).",
    "Insert lock cylinder: push the lock cylinder into the base plate until it clicks. Tool: cylinder gauge. "
    "Part: 1 lock cylinder p11841.",
    "Fit latch bolt: slide the latch bolt into its guide and hook in the return spring. Tool: spring hook. "
    "Part: 1 latch bolt p11849, 1 return spring p11850.",
    "Grease latch guide: apply a thin film of grease along the bolt guide. Tool: grease gun.",
    "Fit rear cover: put the rear cover on and drive in the two screws. Tool: torque driver. "
    "Part: 1 rear cover p11851, 2 M5 Torx screws p11846.",
    "Key test: turn the key both ways and check that the latch bolt retracts fully. Tool: lock test rig.",
]

SSH74_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Predecessors")
SSH74_ROWS = [
    (10, "Clamp mounting plate", "Clamp the mounting plate in the hinge jig, lugs up.", "hinge jig",
     "1 mounting plate p11858 (base)", 0.5, None),
    (20, "Ream lug bores", "Ream both lug bores to size and blow out the chips.", "hand reamer",
     None, 1, "10"),
    (30, "Grease swing arm", "Grease the pivot eye of the swing arm.", "grease gun",
     "1 swing arm p11859", 0.5, "10"),
    (40, "Press bushings", "Press the two nylon bushings into the reamed lugs.", "arbor press",
     "2 nylon bushings p11853", 0.75, "20"),
    (50, "Insert hinge pin", "Align the swing arm between the lugs and press the hinge pin through.", "arbor press",
     "1 hinge pin p11854", 1, "30; 40"),
    (60, "Fasten pin retainer", "Fit the pin retainer and drive in its screw.", "torque driver",
     "1 M5 Torx screws p11846", 0.5, "50"),
    (70, "Swing test", "Swing the arm through its full travel twenty times and check for binding.", "hinge test rig",
     None, 2, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Camper rear door lock CRL18 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the lock cylinders in their trays until step 2.")
    for text in CRL18_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind390"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SSH74 routing"
    ws.append(["Routing sheet: swing-out step hinge SSH74"])
    ws.append(["Hinge cell 2. Ream before pressing, never after."])
    ws.append([])
    ws.append(list(SSH74_HEADER))
    for row in SSH74_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 16, 30, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "crl18-assembly.docx")
    make_xlsx(DOCS / "ssh74-routing.xlsx")
