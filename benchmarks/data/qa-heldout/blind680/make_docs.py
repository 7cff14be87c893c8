"""Generate the Word and Excel documents of the blind680 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rcv59-assembly.docx (python-docx: a heading, a note and Word-numbered paragraphs, no times)
and docs/psb73-routing.xlsx (openpyxl: a title row and a step table with op codes 10-80, times in seconds).
The Markdown table (acv26) and the prose text (swb17) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RCV59_PARAS = [
    "Clamp valve housing: clamp the valve housing in the valve vise, inlet side down. Tool: valve vise. "
    "Part: 1 valve housing p16686 (base).",
    "Insert ball guide: drop the ball guide into the housing bore. Tool: assembly tweezers. "
    "Part: 1 ball guide p16687. After: 1.",
    "Place check ball: place the check ball in the ball guide. Tool: assembly tweezers. "
    "Part: 1 check ball p16688. After: 2.",
    "Press bleed pin: press the bleed pin into the side port of the housing. Tool: arbor press. "
    "Part: 1 bleed pin p16689. After: 1.",
    "Set poppet spring: set the poppet spring on top of the check ball. Tool: assembly tweezers. "
    "Part: 1 poppet spring p16684. After: 3.",
    "Screw hex cap: fit the O-ring on the hex cap and screw the cap into the housing. Tool: torque wrench. "
    "Part: 1 hex cap p16698, 1 O-ring 12x2 p16681. After: 4, 5.",
    "Leak test: pressurise the tank side and check that the ball holds without leakage. Tool: leak test bench. "
    "After: 6.",
]

PSB73_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load bracket blank", "Place the steel bracket blank in the bracket fixture, flange down.",
     "bracket fixture", "1 steel bracket p16691 (base)", 15, ""),
    (20, "Press clinch nuts", "Press the four clinch nuts into the bracket flange.",
     "arbor press", "4 clinch nuts M4 p16692", 48, "10"),
    (30, "Fit rubber grommets", "Push the two rubber grommets into the mounting holes.",
     "grommet pliers", "2 rubber grommets p16693", 36, "10"),
    (40, "Mount pressure switch", "Set the pressure switch on the bracket and drive in the two screws.",
     "torque driver", "1 pressure switch p16694; 2 M4 screws p16695", 55, "20; 30"),
    (50, "Connect unloader tube", "Push the unloader tube onto the unloader port of the switch and tighten the nut.",
     "open-end wrench", "1 unloader tube p16696", 42, "40"),
    (60, "Seal switch port", "Coat the pressure port thread of the switch with thread sealant.",
     "sealant applicator", "1 thread sealant p16690", 20, "40"),
    (70, "Snap terminal cover", "Snap the terminal cover over the switch terminals until it clicks.",
     "bracket fixture", "1 terminal cover p16697", 18, "50; 60"),
    (80, "Final inspection", "Check the cut-in and cut-out points of the switch on the test manifold.",
     "test manifold", "", 30, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Receiver check valve RCV59 — assembly instruction", level=1)
    doc.add_paragraph("Note: parts must be free of oil and chips.")
    for text in RCV59_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind680"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "PSB73"
    ws.append(["Routing sheet — pressure switch bracket PSB73"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in PSB73_ROWS:
        ws.append(list(row))
    for cell in ws[3]:
        cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 70, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind680"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rcv59-assembly.docx")
    make_xlsx(DOCS / "psb73-routing.xlsx")
