"""Generate the Excel and Word documents of the blind319 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qrp8-routing.xlsx (openpyxl, title row above an op-coded step table, times in seconds) and
docs/qpa6-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (gmt5) and the numbered plain-text instruction (gmr3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QRP8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load plate blank", "Put the anodised plate blank in the plate fixture, dovetail down.", "plate fixture",
     "1 plate blank p10672 (base)", 12, ""),
    (20, "Bond rubber pad", "Dispense adhesive on the top face and press the rubber pad on.", "adhesive dispenser",
     "1 rubber pad p10673", 45, "10"),
    (30, "Insert camera screw", "Push the camera mounting screw up through the long slot.", "screw inserter",
     "1 camera mounting screw p10674", 20, "20"),
    (40, "Fit D-ring", "Fold the D-ring into the screw head and crimp the hinge.", "crimping pliers",
     "1 D-ring p10675", 25, "30"),
    (50, "Drive safety stops", "Drive the two safety stop screws into the plate ends.", "torque driver",
     "2 safety stop screws p10676", 30, "10"),
    (60, "Laser-mark scale", "Mark the length scale on the side of the plate.", "laser marker", "", 60, "50"),
    (70, "Fit test", "Slide the plate into the reference clamp and check it locks without play.", "reference clamp",
     "", 35, "40; 60"),
]

QPA6_PARAS = [
    "Load clamp body: set the clamp body in the assembly nest, jaw guide up. Tool: assembly nest. "
    "Part: 1 clamp body p10677 (base).",
    "Fit clamp jaw: slide the clamp jaw into the guide of the body. Tool: soft mallet. "
    "Part: 1 clamp jaw p10678. After: 1.",
    "Drive safety stops: drive both safety stop screws into the ends of the guide. Tool: torque driver. "
    "Part: 2 safety stop screws p10676. After: 1.",
    "Grease spindle: apply a thin film of grease to the jaw spindle thread. Tool: grease syringe. After: 2.",
    "Thread lock knob: screw the lock knob onto the spindle until the jaw closes. Tool: knob driver. "
    "Part: 1 lock knob p10679. After: 3, 4.",
    "Clamp force test: clamp a reference plate and measure the holding force. Tool: force gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: quick-release plate QRP8"])
    ws.append([])
    for row in QRP8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Quick-release clamp QPA6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the clamp jaws free of grease except on the spindle.")
    for text in QPA6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind319"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "qrp8-routing.xlsx")
    make_docx(DOCS / "qpa6-assembly.docx")
