"""Generate the Word and Excel documents of the blind702 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/kbz2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/btl3-routing.xlsx (openpyxl, a title row, a revision note and a step table with op codes 10-70,
times in seconds). The Markdown table (kbz6) and the prose text (btl5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KBZ2_PARAS = [
    "Load bezel frame: set the bezel frame face down in the bezel nest. Tool: bezel nest. "
    "Part: 1 bezel frame p17040 (base).",
    "Fit fingerprint sensor: press the fingerprint sensor into the round opening of the frame. Tool: sensor press. "
    "Part: 1 fingerprint sensor p17057. After: 1.",
    "Apply gasket: roll the perimeter gasket into the frame groove. Tool: gasket roller. "
    "Part: 1 perimeter gasket p17043. After: 1.",
    "Mount keypad PCB: lay the keypad PCB over the sensor and drive in the four screws. Tool: torque driver. "
    "Part: 1 keypad PCB p17044, 4 M2 screws p17045. After: 2.",
    "Solder sensor leads: solder the sensor leads to the pads on the PCB. Tool: soldering iron. After: 4.",
    "Snap back cover: snap the back cover onto the frame over the gasket. Tool: snap fixture. "
    "Part: 1 back cover p17047. After: 3, 5.",
    "Fingerprint test: enrol a test finger and check that the sensor accepts it three times. Tool: keypad tester. "
    "After: 6.",
]

BTL3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load tray housing", "Place the battery tray housing in the latch fixture.", "latch fixture",
     "1 tray housing p17050 (base)", 15, None),
    (20, "Insert latch slider", "Slide the latch slider into the housing guide.", "latch fixture",
     "1 latch slider p17051", 25, "10"),
    (30, "Hook return spring", "Hook the return spring between the slider and the housing post.", "spring hook",
     "1 return spring p17052", 35, "20"),
    (40, "Press pivot pin", "Press the pivot pin through the release lever and the housing.", "arbor press",
     "1 release lever p17053; 1 pivot pin p17054", 30, "10"),
    (50, "Fit latch cover", "Put the latch cover on and drive in the two screws.", "torque driver",
     "1 latch cover p17055; 2 M2 screws p17045", 40, "30; 40"),
    (60, "Snap release button", "Snap the release button onto the lever end.", "snap fixture",
     "1 release button p17056", 20, "50"),
    (70, "Cycle test", "Work the latch 20 times and check that it locks every time.", "latch cycle tester",
     None, 90, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fingerprint keypad bezel KBZ2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the sensor window covered with its protective film until the test.")
    for text in KBZ2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind702"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BTL3"
    ws["A1"] = "Routing sheet: battery tray latch BTL3"
    ws["A2"] = "Revision: C"
    for r, row in enumerate(BTL3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "kbz2-assembly.docx")
    make_xlsx(DOCS / "btl3-routing.xlsx")
