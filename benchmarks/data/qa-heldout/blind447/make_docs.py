"""Generate the Word and Excel documents of the blind447 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/stw12-assembly.docx (python-docx, heading and numbered paragraphs with After, no times) and
docs/pmu31-routing.xlsx (openpyxl, title line and a step table with op codes, times in seconds).
The Markdown table (pmu24) and the numbered plain text (stw7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

STW12_PARAS = [
    "Mount wheel centre: clamp the cast-iron wheel centre in the hub fixture. Tool: hub fixture. "
    "Part: 1 cast-iron wheel centre p12818 (base).",
    "Press bearings: press the two ball bearings into the hub bore. Tool: bearing press. "
    "Part: 2 ball bearings p12814. After: 1.",
    "Fit grease nipple: screw the grease nipple into the tapped hole in the hub. Tool: torque wrench. "
    "Part: 1 grease nipple p12819. After: 1.",
    "Push in axle: push the steering axle through both bearings. Tool: axle press. "
    "Part: 1 steering axle p12816. After: 2.",
    "Snap circlips: snap the circlips into the axle grooves on both sides. Tool: circlip pliers. "
    "Part: 2 circlips p12817. After: 4.",
    "Grease hub: pump grease through the nipple until it shows at the bearing seals. Tool: grease gun. After: 3, 5.",
    "Runout check: turn the wheel on the stand and measure the tread runout. Tool: spin test stand. After: 6.",
]

PMU31_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load pump body", "Place the low-profile pump body in the pump fixture.", "pump fixture",
     "1 low-profile pump body p12809 (base)", 25, None),
    (20, "Install U-cup seal", "Press the U-cup seal into the piston bore.", "seal press",
     "1 U-cup seal p12801", 40, "10"),
    (30, "Fit pump piston", "Oil the short-stroke piston and slide it into the bore.", "piston guide",
     "1 short-stroke piston p12810", 35, "20"),
    (40, "Screw in release valve", "Screw the release valve cartridge into the front port.", "torque wrench",
     "1 release valve p12803", 60, "10"),
    (50, "Bolt lever bracket", "Bolt the pump lever bracket onto the body with two screws.", "torque wrench",
     "1 lever bracket p12811; 2 M6 screws p12807", 50, "30; 40"),
    (60, "Hook return spring", "Hook the piston return spring between the bracket and the body.", "spring hook",
     "1 return spring p12812", 20, "50"),
    (70, "Bleed pump", "Open the release valve and pump ten strokes to push the air out.", "bleed adapter",
     None, 90, "60"),
    (80, "Leak test", "Pressurise the unit on the bench and check every joint for leaks.", "test bench",
     None, 150, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cast-iron steering wheel STW12 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the cast wheel centre.")
    for text in STW12_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind447"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: low-profile pump unit PMU31"
    for r, row in enumerate(PMU31_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "stw12-assembly.docx")
    make_xlsx(DOCS / "pmu31-routing.xlsx")
