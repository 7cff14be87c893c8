"""Generate the Word and Excel documents of the blind220 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rcx6-assembly.docx (python-docx: heading, a note, Word-numbered work instruction
paragraphs, times mixed in seconds and minutes) and docs/fbk3-routing.xlsx (openpyxl: title
lines above a routing table with op codes 10-70, times in seconds).
The Markdown table (cmc2) and the prose text (dos5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RCX6_PARAS = [
    "Clamp housing: clamp the clutch housing upside down in the deck fixture. Tool: deck fixture. "
    "Part: 1 clutch housing p6882 (base). Time: 30 s.",
    "Press cam bushing: press the cam bushing into the housing bore until it is flush. Tool: arbor press. "
    "Part: 1 cam bushing p6883. Time: 45 s. After: 1.",
    "Fit jaw springs: hook the two jaw springs onto the jaw posts of the housing. Tool: spring hook. "
    "Part: 2 jaw springs p6884. Time: 1 min. After: 1.",
    "Mount cam jaw: set the cam jaw on the bushing and drive the axle pin through jaw and housing. "
    "Tool: pin punch. Part: 1 cam jaw p6885, 1 axle pin p6886. Time: 1.5 min. After: 2, 3.",
    "Install lever handle: fit the lever handle over the cam jaw and fasten it with the four cap screws. "
    "Tool: torque wrench. Part: 1 lever handle p6887, 4 M6 cap screws p6880. Time: 2 min. After: 4.",
    "Seal deck face: roll the deck gasket onto the underside of the housing. Tool: gasket roller. "
    "Part: 1 deck gasket p6881. Time: 40 s. After: 5.",
    "Load test: pull a test line through the clutch and check that the jaw holds the rated load. "
    "Tool: load tester. Time: 3 min. After: 6.",
]

FBK3_TITLE = ["Routing sheet: fairlead block FBK3", "Deck hardware line, station 5"]
FBK3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Mount lower cheek", "Place the lower cheek plate in the block fixture", "block fixture",
     "1 lower cheek plate p6888 (base)", 25, ""),
    (20, "Press sheave bearing", "Press the needle bearing into the sheave hub", "arbor press",
     "1 sheave p6889; 1 needle bearing p6890", 50, "10"),
    (30, "Bolt becket", "Bolt the becket to the lower cheek plate", "torque wrench",
     "1 becket p6891; 2 M6 cap screws p6880", 40, "10"),
    (40, "Insert sheave", "Set the sheave on the lower cheek and drive the sheave axle through it", "soft mallet",
     "1 sheave axle p6892", 35, "20"),
    (50, "Grease sheave", "Grease the sheave bearing through the nipple in the axle", "grease gun", "", 20, "40"),
    (60, "Close cheeks", "Lay the upper cheek plate over the axle and tighten the screws", "torque wrench",
     "1 upper cheek plate p6893; 4 M6 cap screws p6880", 70, "30; 50"),
    (70, "Proof load test", "Hang the block on the test rig and apply the proof load", "load tester", "", 90, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rope clutch RCX6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the jaw teeth free of grease.")
    for text in RCX6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind220"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    for line in FBK3_TITLE:
        ws.append([line])
    ws.append([])
    for row in FBK3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 16, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind220"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rcx6-assembly.docx")
    make_xlsx(DOCS / "fbk3-routing.xlsx")
