"""Generate the Word and Excel documents of the blind565 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bdh3-assembly.docx (python-docx: heading, a note line, numbered List Number paragraphs,
no times, After fields with a branch and a join) and docs/cbh6-routing.xlsx (openpyxl: title row,
one step table, times in minutes, no After column, so the steps follow document order).
The Markdown table (wgc4) and the numbered plain-text document (skg2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BDH3_PARAS = [
    "Clamp body: clamp the belay device body in the hinge fixture, knuckle up. Tool: hinge fixture. "
    "Part: 1 belay body p14770 (base).",
    "Fit side plate: lay the swing side plate against the hinge knuckle of the body. Tool: hinge fixture. "
    "Part: 1 side plate p14771. After: 1.",
    "Insert torsion spring: set the torsion spring into the knuckle pocket with both legs toward the body. "
    "Tool: spring tweezers. Part: 1 torsion spring p14772. After: 1.",
    "Press hinge pin: press the hinge pin through knuckle, spring and side plate, one spacer washer on each side. "
    "Tool: rivet press. Part: 1 hinge pin p14773, 2 spacer washers p14774. After: 2, 3.",
    "Tighten stop screw: drive in the stop screw that limits the swing of the side plate. Tool: torque driver. "
    "Part: 1 stop screw p14775. After: 4.",
    "Hinge swing test: swing the side plate open and let it go; the spring must bring it back to the body. "
    "Tool: swing test rig. After: 5.",
]

CBH6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    (1, "Clamp housing", "Clamp the cam housing in the hinge fixture", "hinge fixture",
     "1 cam housing p14776 (base)", 0.5),
    (2, "Insert brake cam", "Set the brake cam into the housing between the side walls", "cam tweezers",
     "1 brake cam p14777", 1),
    (3, "Fit torsion spring", "Hook the torsion spring on the cam so the cam is pushed to the open position",
     "spring tweezers", "1 torsion spring p14772", 0.75),
    (4, "Press hinge pin", "Press the hinge pin through housing and cam with a spacer washer on each side",
     "rivet press", "1 hinge pin p14773; 2 spacer washers p14774", 1),
    (5, "Screw release handle", "Put the release handle on the cam shaft and drive in the handle screw",
     "torque driver", "1 release handle p14778; 1 handle screw p14779", 1.5),
    (6, "Lubricate hinge", "Put a drop of grease on both pin ends and on the cam pivot", "grease gun", "", 0.25),
    (7, "Brake function test", "Load a test rope, pull it fast and check that the cam locks the rope",
     "brake test rig", "", 2),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Belay device hinge BDH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: no oil on the hinge pin at this station.")
    for text in BDH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind565"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CBH6"
    ws.append(["Routing: assisted-braking belay hinge CBH6"])
    ws.append([])
    for row in CBH6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bdh3-assembly.docx")
    make_xlsx(DOCS / "cbh6-routing.xlsx")
