"""Generate the Excel and Word documents of the blind344 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lma47-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes
10-80, times in minutes, a Preceding ops column) and docs/hrx93-assembly.docx (python-docx: a
heading, a note paragraph and Word-numbered step paragraphs with After references, no times).
The Markdown table (wdh61) and the numbered plain-text instruction (scl58) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LMA47_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops")
LMA47_ROWS = [
    (10, "Load gear housing", "Place the gear housing in the housing nest, gear side up.", "housing nest",
     "1 gear housing p11087 (base)", 0.5, None),
    (20, "Press in motor", "Press the synchronous motor into the housing until the flange sits.", "arbor press",
     "1 synchronous motor p11088", 1, 10),
    (30, "Fit worm gear", "Push the worm gear onto the motor shaft.", "shaft press",
     "1 worm gear p11089", 0.75, 20),
    (40, "Insert cam wheel", "Set the cam wheel on its post so it meshes with the worm position.", "ESD tweezers",
     "1 cam wheel p11090", 0.5, 10),
    (50, "Grease gear train", "Dose gear grease on the worm and the cam wheel teeth.", "grease dispenser",
     "1 gear grease p11091", 0.5, "30; 40"),
    (60, "Mount lock switch", "Snap the microswitch into its slot so the cam wheel actuates it.", "snap fixture",
     "1 microswitch p11092", 0.75, 50),
    (70, "Close housing", "Place the housing cover and drive in the three M4 screws.", "torque driver",
     "1 housing cover p11093; 3 M4 screws p11094", 1, 60),
    (80, "Function test", "Power the motor, check the latch stroke and the switch signal.", "motor test rig",
     "", 2, 70),
]

HRX93_PARAS = [
    "Mount receiver frame: clamp the receiver frame in the hinge fixture. Tool: hinge fixture. "
    "Part: 1 receiver frame p11095 (base).",
    "Press guide bushing: press the guide bushing into the frame slot. Tool: arbor press. "
    "Part: 1 guide bushing p11096. After: 1.",
    "Fit locking lever: lay the locking lever on the frame pivot boss. Tool: lever gauge. "
    "Part: 1 locking lever p11097. After: 1.",
    "Clip lever pivot: snap the two retaining clips onto the lever pivot. Tool: circlip pliers. "
    "Part: 2 retaining clips p11086. After: 2, 3.",
    "Screw mounting plate: put the mounting plate on the frame and tighten the two M4 screws. Tool: torque driver. "
    "Part: 1 mounting plate p11098, 2 M4 screws p11094. After: 4.",
    "Check lever travel: push the hinge arm dummy in and check that the locking lever travels freely. "
    "Tool: go/no-go gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "LMA47 routing"
    ws.append(["Routing sheet: oven door latch motor LMA47"])
    ws.append(["Line 5, latch cell. Keep grease off the switch contacts."])
    ws.append([])
    ws.append(list(LMA47_HEADER))
    for row in LMA47_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 66, 18, 44, 11, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Door hinge receiver HRX93 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves, the frame edges are sharp.")
    for text in HRX93_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind344"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lma47-routing.xlsx")
    make_docx(DOCS / "hrx93-assembly.docx")
