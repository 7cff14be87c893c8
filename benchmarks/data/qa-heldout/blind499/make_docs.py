"""Generate the Excel and Word documents of the blind499 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fgb3-routing.xlsx (openpyxl: a title line, then a routing table with op codes 10-80,
times in seconds, preceding ops) and docs/lbc5-assembly.docx (python-docx: heading, a note line and
numbered paragraphs with After clauses, no times).
The Markdown table (tca6) and the prose text (mlx4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FGB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load rotor shaft", "Place the hollow rotor shaft in the chuck nest.", "chuck nest",
     "1 rotor shaft p13667 (base)", 15, ""),
    (20, "Insert clamping sleeve", "Press the slotted clamping sleeve into the shaft bore.", "chuck press",
     "1 clamping sleeve p13668", 30, "10"),
    (30, "Fit pressure spring", "Drop the pressure spring into the rear of the shaft.", "spring tweezers",
     "1 pressure spring p13669", 20, "10"),
    (40, "Press release piston", "Press the release piston onto the spring until it clicks.", "chuck press",
     "1 release piston p13670", 25, "20; 30"),
    (50, "Set retaining ring", "Snap the retaining ring into the groove behind the piston.", "circlip pliers",
     "1 retaining ring p13661", 20, "40"),
    (60, "Balance rotor", "Spin the rotor on the balancing machine and correct the heavy spot.", "balancing machine",
     "", 75, "50"),
    (70, "Screw thrust cap", "Screw the thrust cap onto the shaft end and tighten it.", "torque driver",
     "1 thrust cap p13671", 30, "50"),
    (80, "Check bur retention", "Insert a test bur and measure the pull-out force.", "pull-out gauge",
     "", 45, "60; 70"),
]

LBC5_PARAS = [
    "Mount chuck housing: seat the chuck housing in the chuck press. Tool: chuck press. "
    "Part: 1 chuck housing p13672 (base).",
    "Insert latch slide: push the latch slide into the housing slot. Tool: micro tweezers. "
    "Part: 1 latch slide p13673. After: 1.",
    "Fit latch spring: set the latch spring behind the latch slide. Tool: micro tweezers. "
    "Part: 1 latch spring p13674. After: 2.",
    "Press drive sleeve: press the drive sleeve into the housing bore. Tool: chuck press. "
    "Part: 1 drive sleeve p13675. After: 1.",
    "Set retaining ring: snap the retaining ring into the housing groove. Tool: circlip pliers. "
    "Part: 1 retaining ring p13661. After: 3, 4.",
    "Grease latch: apply two drops of handpiece grease to the latch slide. Tool: grease dispenser. After: 5.",
    "Check latch function: insert the latch gauge bur and check that it locks and releases. Tool: latch gauge. "
    "After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: friction-grip bur chuck FGB3"
    for r, row in enumerate(FGB3_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Latch bur chuck LBC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: no standard times are released for this product yet.")
    for text in LBC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind499"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fgb3-routing.xlsx")
    make_docx(DOCS / "lbc5-assembly.docx")
