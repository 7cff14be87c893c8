"""Generate the Word and Excel documents of the blind150 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ffh2-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/tcv8-routing.xlsx (openpyxl, a title line above a step table with op codes 10-60, times in seconds).
The Markdown table (rwh3) and the numbered plain-text instruction (xel5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FFH2_PARAS = [
    "Clamp filter head: clamp the fuel filter head in the housing fixture, ports up. Tool: housing fixture. "
    "Part: 1 fuel filter head p5584 (base).",
    "Screw in hose barbs: thread the two hose barbs with sealant into the inlet and outlet ports. "
    "Tool: torque wrench. Part: 2 hose barbs p5585. After: 1.",
    "Fit bleed screw: screw the bleed screw into the top port finger tight. Tool: screwdriver. "
    "Part: 1 bleed screw p5586. After: 1.",
    "Seat O-ring: lay the O-ring in the cartridge groove and wet it with diesel. Tool: O-ring pick. "
    "Part: 1 O-ring p5581. After: 1.",
    "Spin on cartridge: screw the filter cartridge onto the head until the seal touches, then a further "
    "three-quarter turn. Tool: filter strap wrench. Part: 1 filter cartridge p5587. After: 4.",
    "Leak test: pressurise the head with air through the inlet barb and check all ports. Tool: leak tester. "
    "After: 2, 3, 5.",
]

TCV8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cover", "Place the thermostat cover in the cover nest, flange down.", "cover nest",
     "1 thermostat cover p5579 (base)", 15, ""),
    (20, "Insert thermostat", "Drop the thermostat into the cover pocket, wax element first.", "insertion jig",
     "1 thermostat p5580", 25, "10"),
    (30, "Fit O-ring", "Roll the O-ring into the flange groove.", "O-ring pick", "1 O-ring p5581", 20, "20"),
    (40, "Screw in temperature sender", "Screw the temperature sender into the side boss.", "torque wrench",
     "1 temperature sender p5582", 35, "10"),
    (50, "Mount hose spigot", "Set the hose spigot on the cover and drive in both screws.", "torque driver",
     "1 hose spigot p5583; 2 M6 screws p5578", 50, "30; 40"),
    (60, "Pressure test", "Pressurise the cover on the test plate and watch the gauge.", "leak tester", "", 60, "50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fuel filter head FFH2 — assembly instruction", level=1)
    doc.add_paragraph("Note: no open flame near the station; diesel-wetted parts.")
    for text in FFH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind150"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TCV8"
    ws.append(["Thermostat cover TCV8 — routing sheet"])
    ws.append([])
    for row in TCV8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ffh2-assembly.docx")
    make_xlsx(DOCS / "tcv8-routing.xlsx")
