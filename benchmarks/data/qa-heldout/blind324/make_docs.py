"""Generate the Word and Excel documents of the blind324 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sbh3-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times,
no predecessors: document order) and docs/dwm8-routing.xlsx (openpyxl, title row, a note row and a
step table with op codes 10-90, times in seconds, an After column of op codes).
The Markdown table (rsb6) and the numbered text (wmx5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SBH3_PARAS = [
    "Mount gearbox base: clamp the gearbox base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 gearbox base p10753 (base).",
    "Insert brush motor: press the brush motor into the motor pocket of the base. Tool: motor press. "
    "Part: 1 brush motor p10754.",
    "Solder motor leads: solder the two motor leads to the connector pads. Tool: soldering iron.",
    "Place worm gear: push the worm gear onto the motor shaft. Tool: gear tweezers. "
    "Part: 1 worm gear p10755.",
    "Secure worm gear: snap the retaining clip into the shaft groove. Tool: clip pliers. "
    "Part: 1 retaining clip p10744.",
    "Close gearbox lid: set the gearbox lid on the base and drive the three M2 screws. Tool: torque screwdriver. "
    "Part: 1 gearbox lid p10756, 3 M2 screws p10742.",
    "Spin test: run the gearbox at rated voltage and listen for gear noise. Tool: bench power supply.",
]

DWM8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (10, "Load gearbox housing", "Place the gearbox housing in the module fixture", "module fixture",
     "1 gearbox housing p10745 (base)", 15, ""),
    (20, "Press bearings", "Press the two ball bearings into the housing bores", "arbor press",
     "2 ball bearings p10749", 40, "10"),
    (30, "Insert wheel axle", "Push the wheel axle through both bearings", "arbor press",
     "1 wheel axle p10748", 25, "20"),
    (40, "Mount drive motor", "Set the drive motor in the housing and fasten it with four M2 screws",
     "torque screwdriver", "1 drive motor p10746; 4 M2 screws p10742", 50, "10"),
    (50, "Fit gear train", "Place the spur gear set between the motor pinion and the axle", "gear tweezers",
     "1 spur gear set p10747", 35, "30; 40"),
    (60, "Solder encoder board", "Solder the encoder board to the motor terminals", "soldering iron",
     "1 encoder board p10752", 60, "40"),
    (70, "Mount drive wheel", "Press the drive wheel onto the axle end", "arbor press",
     "1 drive wheel p10750", 45, "50"),
    (80, "Hook suspension spring", "Hook the suspension spring between the housing and the swing arm",
     "spring hook", "1 suspension spring p10751", 20, "70"),
    (90, "Run-in test", "Run the motor forward and reverse on the test bench and log the current",
     "motor test bench", "", 90, "60; 80"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Side brush gearbox SBH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the worm gear free of grease until the lid is closed.")
    for text in SBH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind324"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "DWM8"
    ws["A1"] = "Drive wheel module DWM8"
    ws["A2"] = "Note: ESD mat required at the soldering position."
    for i, row in enumerate(DWM8_ROWS, start=4):
        for j, v in enumerate(row, start=1):
            ws.cell(row=i, column=j, value=v)
    for col, w in zip("ABCDEFG", (6, 24, 60, 20, 42, 9, 8)):
        ws.column_dimensions[col].width = w
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sbh3-assembly.docx")
    make_xlsx(DOCS / "dwm8-routing.xlsx")
