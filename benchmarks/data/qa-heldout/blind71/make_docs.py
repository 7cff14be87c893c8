"""Generate the Word and Excel documents of the blind71 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/chl5-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/wbd8-routing.xlsx (openpyxl, one sheet with a title row
and a step table, op codes 10-80, times in seconds). The Markdown table (evp2) and the numbered
plain-text document (cin3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CHL5_PARAS = [
    "Mount holster body: clamp the holster body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 holster body p6841 (base).",
    "Insert rubber liner: press the rubber liner into the plug cavity. Tool: seal press. "
    "Part: 1 rubber liner p6842.",
    "Fit drain grommet: push the drain grommet into the hole at the bottom of the cavity. Tool: grommet pliers. "
    "Part: 1 drain grommet p6843.",
    "Attach cable hook: screw the cable hook to the side of the holster body. Tool: torque driver. "
    "Part: 1 cable hook p6844, 3 M4 screws p6805.",
    "Mount wall bracket: set the holster on the wall bracket and snap it in. Tool: assembly fixture. "
    "Part: 1 wall bracket p6845.",
    "Visual check: check the liner seating and the hook screws under the inspection lamp. Tool: inspection lamp.",
]

WBD8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Place door panel", "Lay the door panel face down in the door nest", "door nest",
     "1 door panel p6821 (base)", 25, ""),
    (20, "Bond viewing window", "Apply the adhesive bead and set the viewing window into the panel", "glue dispenser",
     "1 viewing window p6822; 1 adhesive cartridge p6823", 95, "10"),
    (30, "Press hinge pins", "Press the two hinge pins into the hinge lugs", "hinge press",
     "2 hinge pins p6824", 40, "10"),
    (40, "Fit door gasket", "Roll the door gasket into the perimeter groove", "gasket roller",
     "1 door gasket p6825", 70, "10"),
    (50, "Mount lock cylinder", "Insert the lock cylinder and fasten it with two screws", "torque driver",
     "1 lock cylinder p6826; 2 M4 screws p6805", 55, "30"),
    (60, "Hang door on frame", "Hang the door on the wallbox frame and secure the hinges", "torque driver",
     "1 door frame p6827", 65, "20; 40; 50"),
    (70, "Apply type label", "Stick the type label on the inside of the door", "label printer",
     "1 type label p6828", 15, "60"),
    (80, "Door swing check", "Open and close the door and check latch and gasket contact", "feeler gauge",
     "", 30, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cable holster CHL5 — assembly instruction", level=1)
    for text in CHL5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind71"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: wallbox door WBD8"])
    ws.append([])
    for row in WBD8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "chl5-assembly.docx")
    make_xlsx(DOCS / "wbd8-routing.xlsx")
