"""Generate the Excel and Word documents of the blind333 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/fah2-routing.xlsx (openpyxl: title row, note row, op codes 10-80, Time (s), Preceding ops) and
docs/qph5-assembly.docx (python-docx: heading and numbered paragraphs with After fields, no times).
The Markdown table (phd6) and the prose text (ahk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FAH2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load hinge base", "Place the hinge base in the hinge fixture, lugs up.", "hinge fixture",
     "1 hinge base p10910 (base)", 20, ""),
    (20, "Insert detent spring", "Drop the detent spring into the pocket of the hinge base.", "spring tweezers",
     "1 detent spring p10913", 35, "10"),
    (30, "Mount locking lever", "Set the locking lever over the detent spring and hold it down.", "hinge fixture",
     "1 locking lever p10914", 25, "20"),
    (40, "Grease knuckle", "Brush grease into the bore of the hinge knuckle.", "grease brush",
     "1 hinge knuckle p10911", 30, "10"),
    (50, "Align knuckle", "Set the knuckle between the base lugs and line up the bores.", "alignment pin",
     "", 45, "40"),
    (60, "Press hinge pin", "Press the hinge pin through the lugs and the knuckle.", "arbor press",
     "1 hinge pin p10912", 40, "30; 50"),
    (70, "Fit retaining clip", "Snap the retaining clip into the groove at the end of the hinge pin.",
     "circlip pliers", "1 retaining clip p10915", 20, "60"),
    (80, "Fold test", "Fold and unfold the arm ten times and check that the lever locks every time.",
     "fold test rig", "", 75, "70"),
]

QPH5_PARAS = [
    "Clamp quick-release base: clamp the quick-release base in the collet fixture. Tool: collet fixture. "
    "Part: 1 quick-release base p10916 (base).",
    "Insert locking balls: drop the three locking balls into the radial holes of the base. Tool: ball tweezers. "
    "Part: 3 locking balls p10918. After: 1.",
    "Grease centre bore: brush a thin film of grease into the centre bore. Tool: grease brush. After: 1.",
    "Mount lock ring: push the lock ring over the balls and turn it to the stop. Tool: ring press. "
    "Part: 1 lock ring p10917. After: 2, 3.",
    "Fasten lock ring: drive the three M2 screws through the ring flange. Tool: torque driver. "
    "Part: 3 M2 screws p10905. After: 4.",
    "Balance hub: spin the hub on the balancer and stick a balance sticker on the light side. Tool: prop balancer. "
    "Part: 1 balance sticker p10908. After: 5.",
    "Release test: lock and unlock a test propeller twenty times and check that it never sticks. "
    "Tool: release test gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: folding arm hinge FAH2"])
    ws.append(["Note: grease is the white lithium type from the line-side cabinet."])
    ws.append([])
    for row in FAH2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Quick-release propeller hub QPH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the locking balls in the covered tray until step 2.")
    for text in QPH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind333"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fah2-routing.xlsx")
    make_docx(DOCS / "qph5-assembly.docx")
