"""Generate the Excel and Word documents of the blind668 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/esp72-routing.xlsx (openpyxl: sheet `ESP72`, title row, blank row, step table with
op codes 10-70, `Std. time (min)` numbers and `Preceding ops`) and docs/crs46-assembly.docx
(python-docx: heading, a Note paragraph, List Number paragraphs with Tool / Part / After fields,
no times). The Markdown table (rps38) and the prose text (rsc83) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ESP72_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Clamp spindle", "Clamp the titanium spindle in the soft-jaw vise.", "soft-jaw vise",
     "1 titanium spindle p16486 (base)", 0.5, ""),
    (20, "Press cartridge bearings", "Press both cartridge bearings onto the spindle.", "bearing press",
     "2 cartridge bearings p16481", 1, "10"),
    (30, "Drive bushing", "Drive the DU bushing into the outboard bore of the pedal body.", "bushing driver",
     "1 DU bushing p16487; 1 enduro pedal body p16488", 0.75, "10"),
    (40, "Fit dust seals", "Push a dust seal over each cartridge bearing.", "seal driver",
     "2 dust seals p16483", 0.5, "20"),
    (50, "Insert spindle", "Slide the spindle through the bushing into the pedal body.", "assembly sleeve",
     "", 1, "30; 40"),
    (60, "Tighten end bolt", "Fit the end cap and tighten the end bolt into the spindle end.", "torque wrench",
     "1 end bolt p16489; 1 end cap p16490", 1.25, "50"),
    (70, "Spin check", "Spin the pedal body and check for axial play.", "spin test rig", "", 1.5, "60"),
]

CRS46_PARAS = [
    "Load spring carrier: clamp the spring carrier in the spring fixture. Tool: spring fixture. "
    "Part: 1 spring carrier p16491 (base).",
    "Insert pivot axle: push the pivot axle through both carrier lugs. Tool: arbor press. "
    "Part: 1 pivot axle p16492. After: 1.",
    "Hook spring coils: hook the two spring coils over the pivot axle. Tool: spring hook. "
    "Part: 2 spring coils p16493. After: 2.",
    "Fit tension screw: screw the tension screw into the tension nut in the carrier. Tool: hex driver. "
    "Part: 1 tension screw p16494, 1 tension nut p16495. After: 1.",
    "Set spring preload: turn the tension screw until both spring legs bear on the nut. Tool: hex driver. After: 3, 4.",
    "Rivet cover plate: rivet the cover plate over the spring legs. Tool: rivet press. "
    "Part: 1 cover plate p16496, 2 rivets p16497. After: 5.",
    "Release force check: pull a test cleat out of the spring and read the release force. Tool: force gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "ESP72"
    ws.append(["Routing sheet: enduro pedal spindle ESP72"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in ESP72_ROWS:
        ws.append(list(row))
    for cell in ws[3]:
        cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 26, 60, 18, 46, 16, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cleat retention spring CRS46 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the spring coils for cracks before fitting.")
    for text in CRS46_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind668"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "esp72-routing.xlsx")
    make_docx(DOCS / "crs46-assembly.docx")
