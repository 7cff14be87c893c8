"""Generate the Word and Excel documents of the blind273 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rpv5-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/lav7-routing.xlsx (openpyxl, one sheet, op codes 10-70,
times in seconds, branch and join). The Markdown table (vox3) and the numbered text (svo4) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RPV5_PARAS = [
    "Mount gearbox housing: clamp the gearbox housing in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 gearbox housing p5992 (base).",
    "Press pinion shaft: press the pinion shaft into the gearbox bearings. Tool: arbor press. "
    "Part: 1 pinion shaft p5993.",
    "Insert rack bar: slide the rack bar through the guide until it meshes with the pinion. Tool: rack guide. "
    "Part: 1 rack bar p5994.",
    "Fit window clips: screw both window clips to the end of the rack bar. Tool: torque driver. "
    "Part: 2 window clips p5985.",
    "Grease gear mesh: apply gear grease along the rack teeth and the pinion. Tool: grease gun. "
    "Part: 1 gear grease p5995.",
    "Function test: drive the rack through its full travel and check it runs smoothly. Tool: function test bench.",
]

LAV7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load motor housing", "Place the motor housing in the housing nest", "housing nest",
     "1 motor housing p5986 (base)", 25, ""),
    (20, "Mount gear motor", "Fit the gear motor and drive in the four screws", "torque driver",
     "1 gear motor p5987; 4 M5 screws p5984", 60, "10"),
    (30, "Insert spindle", "Press the lead spindle onto the motor output shaft", "spindle press",
     "1 lead spindle p5988", 40, "20"),
    (40, "Fit limit switches", "Clip the two limit switches into the housing rails", "ESD tweezers",
     "2 limit switches p5989", 35, "10"),
    (50, "Solder wiring", "Solder the wiring loom to the motor and the limit switches", "soldering iron",
     "1 wiring loom p5990", 80, "30; 40"),
    (60, "Close tube cover", "Slide the tube cover over the spindle and screw it down", "torque driver",
     "1 tube cover p5991", 30, "50"),
    (70, "Stroke test", "Run the actuator out and in and record the stroke and current", "stroke test rig",
     "", 120, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rack-and-pinion vent motor RPV5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the gear grease away from the limit switch contacts.")
    for text in RPV5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind273"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "LAV7"
    ws.append(["Routing sheet: linear vent actuator LAV7"])
    ws.append(["24 V ridge vent actuator, 300 mm stroke"])
    ws.append([])
    for row in LAV7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rpv5-assembly.docx")
    make_xlsx(DOCS / "lav7-routing.xlsx")
