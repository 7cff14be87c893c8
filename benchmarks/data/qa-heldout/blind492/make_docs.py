"""Generate the Word and Excel documents of the blind492 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/awo2-assembly.docx (python-docx: heading, a note, numbered paragraphs with After fields, no times)
and docs/slk7-routing.xlsx (openpyxl: a title row, then a step table with op codes 10-80, seconds, Preceding ops).
The Markdown table (wco4) and the prose text (ksl5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AWO2_PARAS = [
    "Clamp base plate: clamp the operator base plate in the operator fixture. Tool: operator fixture. "
    "Part: 1 base plate p13555 (base).",
    "Press drive shaft: press the drive shaft into the bushing of the base plate. Tool: shaft press. "
    "Part: 1 drive shaft p13556. After: 1.",
    "Grease drive gear: apply gear grease to the teeth of the drive gear. Tool: grease dispenser. "
    "Part: 1 gear grease p13540. After: 2.",
    "Rivet scissor arms: rivet the two scissor arms together at the centre pivot and at the shoe ends. "
    "Tool: rivet press. Part: 2 scissor arms p13557, 4 steel rivets p13542. After: 1.",
    "Connect arms to drive: fit the scissor arm shoe onto the drive shaft and tighten the set screw. "
    "Tool: torque driver. Part: 1 M5 set screw p13543. After: 3, 4.",
    "Snap on operator cover: snap the operator cover over the gear housing. Tool: snap fixture. "
    "Part: 1 operator cover p13548. After: 5.",
    "Cycle test: run the operator fully open and closed ten times. Tool: crank test stand. After: 6.",
]

SLK7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load lock base", "Place the lock base in the lock nest, cam bore up.", "lock nest",
     "1 lock base p13549 (base)", 15, ""),
    (20, "Insert locking cam", "Drop the locking cam into the bore of the base.", "cam press",
     "1 locking cam p13550", 30, "10"),
    (30, "Fit detent spring", "Set the detent spring into the pocket of the base.", "spring hook",
     "1 detent spring p13551", 20, "10"),
    (40, "Press pivot pin", "Press the pivot pin through the base and the cam.", "arbor press",
     "1 pivot pin p13552", 25, "20; 30"),
    (50, "Lubricate cam track", "Apply gear grease along the cam track.", "grease dispenser",
     "1 gear grease p13540", 10, "40"),
    (60, "Attach lever handle", "Put the lever handle on the cam square and tighten the set screw.", "torque driver",
     "1 lever handle p13553; 1 M5 set screw p13543", 35, "40"),
    (70, "Function check", "Swing the lever between lock and unlock ten times and check the detent click.",
     "force gauge", "", 45, "50; 60"),
    (80, "Pack with keeper", "Bag the lock with the strike keeper and two countersunk screws.", "bagging machine",
     "1 strike keeper p13554; 2 M4 countersunk screws p13541", 20, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Awning window operator AWO2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the scissor arms for burrs before riveting.")
    for text in AWO2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind492"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: cam sash lock SLK7"])
    ws.append([])
    for row in SLK7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 50, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "awo2-assembly.docx")
    make_xlsx(DOCS / "slk7-routing.xlsx")
