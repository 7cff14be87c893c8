"""Generate the Excel and Word documents of the blind416 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tgh4-routing.xlsx (openpyxl: a title and a revision line above a step table with op codes
10-80, times in seconds, a Preceding ops column) and docs/pgh5-assembly.docx (python-docx: a heading,
a note paragraph and numbered work-instruction paragraphs with After fields, no times).
The Markdown table (rkc3) and the numbered plain-text instruction (hqc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TGH4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp housing", "Clamp the gearbox housing in the housing fixture, motor side up.", "housing fixture",
     "1 gearbox housing p12287 (base)", 25, ""),
    (20, "Press ring gear", "Press the ring gear into the housing bore against the stop.", "arbor press",
     "1 ring gear p12288", 40, "10"),
    (30, "Insert planet carrier", "Insert the planet carrier with its three planet gears into the ring gear.",
     "gear gripper", "1 planet carrier p12289; 3 planet gears p12290", 55, "20"),
    (40, "Fit speed selector", "Push the speed selector slide into the side slot until it clicks.", "selector pliers",
     "1 speed selector p12291", 35, "10"),
    (50, "Grease gears", "Fill grease over the planet gears and the ring gear teeth.", "grease dispenser",
     "1 lithium grease p12285", 30, "30"),
    (60, "Screw end cover", "Put the end cover on and drive in the four cover screws.", "torque driver",
     "1 end cover p12292; 4 cover screws p12293", 75, "40; 50"),
    (70, "Fit retaining ring", "Fit the retaining ring on the output spindle.", "ring pliers",
     "1 retaining ring p12294", 20, "60"),
    (80, "Noise test", "Run the gearbox in both speeds on the test bench and listen for gear noise.",
     "run-in test bench", "", 90, "70"),
]

PGH5_PARAS = [
    "Load gear housing: set the planetary gear housing in the housing fixture. Tool: housing fixture. "
    "Part: 1 planetary gear housing p12299 (base).",
    "Press ring gear: press the ring gear into the housing until it bottoms. Tool: arbor press. "
    "Part: 1 ring gear p12288. After: 1.",
    "Grease ring gear: spread grease over the ring gear teeth. Tool: grease dispenser. "
    "Part: 1 lithium grease p12285. After: 2.",
    "Build planet set: put the three planet gears on the pins of the planet carrier. Tool: gear gripper. "
    "Part: 1 planet carrier p12289, 3 planet gears p12290. After: 1.",
    "Install planet set: lower the planet set into the greased ring gear. Tool: gear gripper. After: 3, 4.",
    "Screw end cover: fit the end cover and drive in the four cover screws. Tool: torque driver. "
    "Part: 1 end cover p12292, 4 cover screws p12293. After: 5.",
    "Spin check: turn the input shaft with the torque tester and check the drag torque. Tool: torque tester. "
    "After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Work instruction: two-speed gearbox housing TGH4"
    for row in TGH4_ROWS:
        ws.append(row)
    # Rows: 1 title, 2 header, 3-10 steps.
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Planetary gear housing PGH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the gear set free of swarf.")
    for text in PGH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind416"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tgh4-routing.xlsx")
    make_docx(DOCS / "pgh5-assembly.docx")
