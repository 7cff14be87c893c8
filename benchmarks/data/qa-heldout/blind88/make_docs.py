"""Generate the Word and Excel documents of the blind88 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lnc2-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/ina7-routing.xlsx (openpyxl, a title row and a routing table with op codes, times in seconds).
The Markdown table (ipk4) and the numbered plain text (bpv5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LNC2_PARAS = [
    "Mount lower housing: place the lower housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 lower housing p7961 (base).",
    "Insert drive spring: set the drive spring over the plunger guide. Tool: spring tweezers. "
    "Part: 1 drive spring p7962. After: 1.",
    "Fit plunger: push the lancet plunger through the drive spring until it latches. Tool: plunger gauge. "
    "Part: 1 lancet plunger p7963. After: 2.",
    "Fit depth dial: clip the depth adjustment dial onto the nose of the housing. Tool: assembly fixture. "
    "Part: 1 depth dial p7964. After: 1.",
    "Install trigger button: press the trigger button and its return spring into the upper housing. "
    "Tool: button press. Part: 1 trigger button p7965, 1 return spring p7966. After: 1.",
    "Close housing: set the upper housing on the lower housing and drive in the two screws. Tool: torque driver. "
    "Part: 1 upper housing p7967, 2 M2 screws p7905. After: 3, 4, 5.",
    "Cocking test: cock and fire the device ten times and check the lancet depth. Tool: depth gauge. After: 6.",
]

INA7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load actuator body", "Seat the actuator body in the holding fixture", "holding fixture",
     "1 actuator body p7921 (base)", 15, ""),
    (20, "Press spray nozzle", "Press the spray nozzle insert with its O-ring into the stem block", "arbor press",
     "1 nozzle insert p7922; 1 O-ring p7945", 25, "10"),
    (30, "Fit dose counter", "Clip the dose counter module into the body window", "counter jig",
     "1 dose counter p7923", 35, "10"),
    (40, "Insert counter spring", "Place the counter return spring behind the counter", "spring tweezers",
     "1 counter spring p7924", 20, "30"),
    (50, "Mount mouthpiece", "Snap the mouthpiece onto the actuator body", "snap fixture",
     "1 mouthpiece p7925", 30, "20; 40"),
    (60, "Fit dust cap", "Push the dust cap over the mouthpiece", "holding fixture",
     "1 dust cap p7926", 10, "50"),
    (70, "Press hinge pin", "Press the hinge pin through the cap lugs", "arbor press",
     "1 hinge pin p7927", 20, "60"),
    (80, "Spray pattern test", "Fire a test canister and check the spray pattern", "spray pattern analyser",
     "", 45, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Lancing device LNC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: sharps container at the station; lancets are not fitted at assembly.")
    for text in LNC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind88"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: inhaler actuator INA7"])
    ws.append([])
    for row in INA7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lnc2-assembly.docx")
    make_xlsx(DOCS / "ina7-routing.xlsx")
