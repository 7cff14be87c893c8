"""Generate the Word and Excel documents of the blind536 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tgd3-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/lep6-routing.xlsx (openpyxl, title rows and a step table, times in minutes).
The Markdown table (rrp5) and the numbered plain text (dck9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TGD3_PARAS = [
    "Set drum body: fix the twin-groove drum body on the assembly mandrel. Tool: assembly mandrel. "
    "Part: 1 drum body p14293 (base).",
    "Press in ball bearing: press the ball bearing into the bore of the drum body. Tool: bearing press. "
    "Part: 1 ball bearing p14281. After: 1.",
    "Insert drive bushing: push the splined drive bushing into the drum centre. Tool: bushing press. "
    "Part: 1 drive bushing p14294. After: 1.",
    "Hook cable nipples: hook the two cable nipples into the pockets of both grooves. Tool: nipple pliers. "
    "Part: 2 cable nipples p14295. After: 1.",
    "Fit damper ring: slip the rubber damper ring over the drive bushing against the bearing. "
    "Tool: assembly mandrel. Part: 1 damper ring p14296. After: 2, 3.",
    "Screw on end cover: put the end cover on the drum and drive in the four screws. Tool: torque driver. "
    "Part: 1 end cover p14297, 4 M4 screws p14292. After: 4, 5.",
    "Run-out check: measure the radial run-out of both grooves. Tool: dial gauge. After: 6.",
]

LEP6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Place end bracket", "Place the end bracket of the lift rail in the rail fixture", "rail fixture",
     "1 end bracket p14298 (base)", 0.5, None),
    (2, "Fit pulley wheel", "Press the ball bearing into the pulley wheel", "bearing press",
     "1 pulley wheel p14280; 1 ball bearing p14281", 1, "1"),
    (3, "Rivet cable stop", "Rivet the cable stop to the end bracket", "rivet gun",
     "1 cable stop p14299", 0.5, "1"),
    (4, "Bolt pulley to bracket", "Push the shoulder bolt through pulley and bracket and tighten the lock nut",
     "torque wrench", "1 shoulder bolt p14284; 1 lock nut p14286", 1.5, "2; 3"),
    (5, "Grease pulley", "Grease the cable groove of the pulley", "grease dispenser", None, 0.5, "4"),
    (6, "Rotation check", "Turn the pulley by hand and check that it runs freely without play", "spin tester",
     None, 2, "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Twin-groove cable drum TGD3 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the groove surfaces for burrs before starting.")
    for text in TGD3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind536"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: lift-rail end pulley LEP6"])
    ws.append(["Line: window regulator, cell 2"])
    ws.append([])
    for row in LEP6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tgd3-assembly.docx")
    make_xlsx(DOCS / "lep6-routing.xlsx")
