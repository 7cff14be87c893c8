"""Generate the Excel and Word documents of the blind642 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scd3-routing.xlsx (openpyxl: title row, note row, header row 4, op codes 10-80,
numeric times in seconds, a Preceding ops column) and docs/hrt8-assembly.docx (python-docx:
heading, a note paragraph, Word-numbered paragraphs with After fields, no times).
The Markdown table (srt9) and the numbered plain text (ssb5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCD3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load damper housing", "Place the damper housing in the housing nest.", "housing nest",
     "1 damper housing p16048 (base)", 15, ""),
    (20, "Insert piston rod", "Push the piston rod into the housing bore.", "rod guide",
     "1 piston rod p16049", 25, "10"),
    (30, "Fill damping oil", "Dose silicone oil into the housing bore.", "oil dosing unit", "", 40, "20"),
    (40, "Hook return spring", "Hook the return spring onto the housing pin.", "spring hook",
     "1 return spring p16050", 30, "10"),
    (50, "Press end seal", "Press the end seal into the housing mouth.", "arbor press",
     "1 end seal p16051", 20, "30"),
    (60, "Mount catch lever", "Set the catch lever on its pivot and secure it with a circlip.", "circlip pliers",
     "1 catch lever p16052; 1 circlip p16044", 35, "40; 50"),
    (70, "Screw on mounting bracket", "Fit the mounting bracket and drive in the two M4 screws.", "torque screwdriver",
     "1 mounting bracket p16053; 2 M4 screws p16047", 30, "60"),
    (80, "Damping test", "Trigger the catch on the damper test rig and measure the closing time.", "damper test rig",
     "", 45, "70"),
]

HRT8_PARAS = [
    "Clamp base frame: clamp the base frame in the truck fixture. Tool: truck fixture. "
    "Part: 1 base frame p16054 (base).",
    "Press axle bushings: press the two axle bushings into the frame bores. Tool: arbor press. "
    "Part: 2 axle bushings p16055. After: 1.",
    "Screw in height adjuster: turn the adjustment bolt into the frame centre. Tool: hex key. "
    "Part: 1 adjustment bolt p16045. After: 1.",
    "Mount steel rollers: put two steel rollers on each axle, pass the axles through the bushings and "
    "secure every end with a circlip. Tool: circlip pliers. "
    "Part: 4 steel rollers p16056, 2 axles p16043, 4 circlips p16044. After: 2.",
    "Attach load plate: set the load plate on the adjuster and tighten the four M4 screws. Tool: torque wrench. "
    "Part: 1 load plate p16057, 4 M4 screws p16047. After: 3, 4.",
    "Grease rollers: grease the roller bearings through the nipples. Tool: grease gun. After: 5.",
    "Load test: run the truck with a 150 kg test load along the test track. Tool: test track. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SCD3"
    ws["A1"] = "Routing sheet: soft-close door damper SCD3"
    ws["A2"] = "Note: keep the oil dosing unit at 20-25 °C."
    for r, row in enumerate(SCD3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Heavy-duty roller truck HRT8 — assembly instruction", level=1)
    doc.add_paragraph("Note: lift the frame with two people.")
    for text in HRT8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind642"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scd3-routing.xlsx")
    make_docx(DOCS / "hrt8-assembly.docx")
