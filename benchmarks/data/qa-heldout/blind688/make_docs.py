"""Generate the Excel and Word documents of the blind688 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tdc52-routing.xlsx (openpyxl, a title line above a step table with op codes 10-70,
times in seconds, a Predecessors column) and docs/lhc46-assembly.docx (python-docx, heading, a
note paragraph and numbered work instruction paragraphs, no times).
The Markdown table (mlh27) and the numbered plain-text file (tcs19) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TDC52_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load coupler hub", "Place the coupler hub in the press nest", "press nest",
     "1 coupler hub p16827 (base)", 15, None),
    (20, "Press drive insert", "Press the steel drive insert into the hub bore", "arbor press",
     "1 drive insert p16828", 30, 10),
    (30, "Fit O-ring", "Roll the O-ring into the groove of the hub", "O-ring cone",
     "1 O-ring p16829", 20, 10),
    (40, "Insert drive pins", "Press the three drive pins into the hub flange", "arbor press",
     "3 drive pins p16830", 45, 20),
    (50, "Mount retaining clip", "Snap the retaining clip onto the hub neck", "clip pliers",
     "1 retaining clip p16831", 25, "30; 40"),
    (60, "Screw spacer washer", "Fit the spacer washer and tighten the centre screw", "torque driver",
     "1 spacer washer p16832; 1 M3 self-tapping screw p16825", 35, 50),
    (70, "Runout test", "Spin the coupler on the test mandrel and measure the runout", "runout gauge",
     None, 60, 60),
]

LHC46_PARAS = [
    "Clamp carrier frame: clamp the carrier frame in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 carrier frame p16833 (base).",
    "Insert upper hook: slide the upper latch hook onto its pivot post. Tool: hook gripper. "
    "Part: 1 upper latch hook p16834. After: 1.",
    "Insert lower hook: slide the lower latch hook onto its pivot post. Tool: hook gripper. "
    "Part: 1 lower latch hook p16835. After: 1.",
    "Hang extension spring: hang the extension spring between the two hook tails. Tool: spring hook. "
    "Part: 1 extension spring p16836. After: 2, 3.",
    "Fit damper pads: press a damper pad onto each hook nose. Tool: pad applicator. "
    "Part: 2 damper pads p16823. After: 4.",
    "Check latch engagement: close the test door on the carrier and check that both hooks catch. "
    "Tool: go/no-go gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TDC52"
    ws.append(["Routing sheet: turntable drive coupler TDC52"])
    ws.append([])
    for row in TDC52_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 52, 16, 50, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Door latch hook carrier LHC46 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the extension springs with the spring hook only.")
    for text in LHC46_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind688"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tdc52-routing.xlsx")
    make_docx(DOCS / "lhc46-assembly.docx")
