"""Generate the Word and Excel documents of the blind219 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/frb3-routing.xlsx (openpyxl, a title row, then a step table with Op codes, times in seconds)
and docs/sjc5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (gnh6) and the numbered plain text (cgr7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FRB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Place bracket plate", "Put the bracket plate in the assembly fixture, bearing bores up.", "assembly fixture",
     "1 bracket plate p6388 (base)", 20, ""),
    (20, "Press roller bearings", "Press one ball bearing into each bearing bore.", "arbor press",
     "2 ball bearings p6389", 45, "10"),
    (30, "Insert roller shaft", "Tap the roller shaft through both bearings.", "soft-face mallet",
     "1 roller shaft p6390", 30, "20"),
    (40, "Mount tension arm", "Bolt the tension arm to the plate with four screws.", "torque driver",
     "1 tension arm p6392; 4 M4 socket screws p6380", 55, "10"),
    (50, "Hook return spring", "Hook the return spring between the tension arm and the plate pin.", "spring hook",
     "1 return spring p6393", 20, "40"),
    (60, "Slide on film roller", "Slide the film roller over the shaft, past the tension arm.", "assembly fixture",
     "1 film roller p6394", 35, "30; 50"),
    (70, "Fit circlips", "Snap a circlip into the groove at each end of the shaft.", "circlip pliers",
     "2 circlips p6391", 25, "60"),
    (80, "Spin check", "Spin the roller by hand and read the run-out on the dial indicator.", "dial indicator",
     "", 40, "70"),
]

SJC5_PARAS = [
    "Clamp jaw carrier: clamp the jaw carrier in the bench vise, sealing face up. Tool: bench vise. "
    "Part: 1 jaw carrier p6381 (base).",
    "Insert heater cartridges: push both heater cartridges into the carrier bores. Tool: cartridge pusher. "
    "Part: 2 heater cartridges p6385. After: 1.",
    "Mount thermocouple: fix the thermocouple in the centre bore between the heaters. Tool: micro screwdriver. "
    "Part: 1 thermocouple p6386. After: 2.",
    "Fit sealing jaw: set the serrated sealing jaw on the carrier face against the stops. Tool: jaw alignment gauge. "
    "Part: 1 sealing jaw p6397. After: 1.",
    "Tighten jaw screws: drive in the four jaw screws crosswise. Tool: torque driver. "
    "Part: 4 M4 socket screws p6380. After: 4.",
    "Connect cable harness: crimp the heater and thermocouple leads into the harness plug. Tool: crimping pliers. "
    "Part: 1 cable harness p6399. After: 3, 5.",
    "Heat test: power the heaters and check the jaw face temperature is even. Tool: thermal camera. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "FRB3"
    ws.append(["Assembly routing: film roller bracket FRB3"])
    ws.append([])
    for row in FRB3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 42, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Sealing jaw carrier SJC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: the heater cartridges must be cold and unplugged while you work on the carrier.")
    for text in SJC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind219"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "frb3-routing.xlsx")
    make_docx(DOCS / "sjc5-assembly.docx")
