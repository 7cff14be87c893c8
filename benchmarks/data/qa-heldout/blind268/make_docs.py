"""Generate the Word and Excel documents of the blind268 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lkt4-assembly.docx (python-docx: heading and numbered paragraphs, no times, no
predecessors: document order) and docs/dcm6-routing.xlsx (openpyxl: title, blank row, step table
with op codes 10-70, times in seconds, predecessor column).
The Markdown table (cfm8) and the numbered plain-text instruction (glk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LKT4_PARAS = [
    "Mount light plate: fix the light plate face down on the assembly fixture. Tool: assembly fixture. "
    "Part: 1 light plate p5793 (base).",
    "Fit LED module: place the LED module on the plate studs and clip it down. Tool: ESD tweezers. "
    "Part: 1 LED module p5794.",
    "Connect pull-chain switch: crimp the switch leads to the LED module wires. Tool: wire crimper. "
    "Part: 1 pull-chain switch p5795.",
    "Screw driver plate: fasten the driver plate over the LED module with the three screws. Tool: torque driver. "
    "Part: 3 M4 screws p5796.",
    "Attach glass shade: twist the frosted glass shade onto the light plate until it locks. Tool: assembly fixture. "
    "Part: 1 frosted glass shade p5797.",
    "Light test: switch on with the pull chain and check the light output. Tool: lux meter.",
]

DCM6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load motor base", "Set the motor base in the shaft fixture", "shaft fixture",
     "1 motor base p5788 (base)", 20, ""),
    (20, "Press hub bearing", "Press the sealed bearing into the base hub", "bearing press",
     "1 sealed bearing p5789", 35, "10"),
    (30, "Mount stator", "Slide the brushless stator onto the hub", "stator jig",
     "1 brushless stator p5790", 45, "20"),
    (40, "Fit driver board", "Clip the driver board into the pocket of the base", "ESD tweezers",
     "1 driver board p5791", 30, "10"),
    (50, "Bond rotor magnets", "Glue the rotor magnets into the outer rotor ring, spacing them with the gauge",
     "magnet gauge", "8 rotor magnets p5792", 150, "30"),
    (60, "Screw rotor cover", "Close the rotor over the stator and drive in the cover screws", "torque driver",
     "4 M5 cover screws p5786", 40, "40; 50"),
    (70, "Speed test", "Run the motor through all six speeds on the test controller", "motor test bench",
     "", 90, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("LED light kit LKT4 — assembly instruction", level=1)
    doc.add_paragraph("Work the steps in the order given.")
    for text in LKT4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind268"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Brushless DC ceiling fan motor DCM6 — routing sheet"
    for i, row in enumerate(DCM6_ROWS):
        for j, val in enumerate(row):
            ws.cell(row=3 + i, column=1 + j, value=val)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lkt4-assembly.docx")
    make_xlsx(DOCS / "dcm6-routing.xlsx")
