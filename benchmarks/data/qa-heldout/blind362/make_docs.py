"""Generate the Excel and Word documents of the blind362 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/bar15-bail-arm.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-70, times as text in seconds and minutes, After naming op codes) and docs/sdk6-star-drag.docx
(python-docx: a heading, a note and Word-numbered work instruction paragraphs, no times).
The Markdown table (fds82) and the prose text (btr4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BAR15_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    (10, "Clamp bail arm", "Clamp the bail arm in the bail fixture, roller end to the right.", "bail fixture",
     "1 bail arm p11387 (base)", "15 s", ""),
    (20, "Press roller bearing", "Press the ball bearing into the line roller seat of the bail arm.", "bearing press",
     "1 roller bearing p11390", "40 s", "10"),
    (30, "Fit line roller", "Slide the line roller over the bearing with the groove facing out.", "roller tweezers",
     "1 line roller p11389", "25 s", "20"),
    (40, "Insert bail spring", "Hook the bail spring into the spring pocket of the bail arm.", "spring hook",
     "1 bail spring p11392", "35 s", "10"),
    (50, "Attach bail wire", "Set both ends of the bail wire on the arm and drive in the two bail screws.", "torque driver",
     "1 bail wire p11388; 2 bail screws p11391", "1.5 min", "30; 40"),
    (60, "Grease roller", "Put a drop of reel grease on the roller edge and turn the roller by hand.", "grease brush",
     "1 reel grease p11383", "20 s", "50"),
    (70, "Trip test", "Open the bail and flip it closed on the trip gauge ten times; it must snap shut every time.",
     "bail trip gauge", "", "1 min", "60"),
]

SDK6_PARAS = [
    "Seat main gear: lay the main gear in the gear fixture, drag recess up. Tool: gear fixture. "
    "Part: 1 main gear p11393 (base).",
    "Grease drag washers: brush reel grease onto both faces of the four fibre drag washers. Tool: grease brush. "
    "Part: 4 fibre drag washers p11394, 1 reel grease p11383. After: 1.",
    "Press gear bushing: press the bronze bushing into the hub of the main gear. Tool: bearing press. "
    "Part: 1 gear bushing p11398. After: 1.",
    "Stack drag washers: stack the greased fibre washers into the gear recess, alternating with the three keyed washers. "
    "Tool: washer tweezers. Part: 3 stainless keyed washers p11382. After: 2, 3.",
    "Fit retaining clip: close the washer stack with the retaining clip. Tool: circlip pliers. "
    "Part: 1 retaining clip p11385. After: 4.",
    "Mount star drag: put the two belleville washers on the shaft, cupped faces together, then run the star drag down "
    "onto them. Tool: torque driver. Part: 2 belleville washers p11397, 1 star drag p11396. After: 5.",
    "Drag check: set the star drag fully closed and read the slip load on the drag scale. Tool: drag scale. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Bail arm BAR15 — assembly routing"])
    ws.append(["Note: bail arm of the SR-40 spinning reel; handle the bail wire by its ends only."])
    ws.append([])
    for row in BAR15_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 40, 9, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Star drag stack SDK6 — assembly instruction", level=1)
    doc.add_paragraph("Note: baitcasting reel main gear drag; no times are set for this stack yet.")
    for text in SDK6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind362"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bar15-bail-arm.xlsx")
    make_docx(DOCS / "sdk6-star-drag.docx")
