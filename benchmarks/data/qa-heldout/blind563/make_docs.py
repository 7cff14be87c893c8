"""Generate the Excel and Word documents of the blind563 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tkn8-routing.xlsx (openpyxl: a title row, a product-family row, a routing table with
op codes 10-80, times in seconds, a "Preceding ops" column) and docs/tdk6-assembly.docx
(python-docx: heading, a note paragraph, numbered work-instruction paragraphs, no times).
The Markdown table (twb4) and the prose text (tsb3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TKN8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load knob body", "Put the knob body into the knob nest, skirt up.", "knob nest",
     "1 knob body p14733 (base)", 10, ""),
    (20, "Press brass insert", "Press the brass insert into the knob hub until it bottoms.", "insert press",
     "1 brass insert p14734", 30, "10"),
    (30, "Clip pointer ring", "Clip the pointer ring onto the knob skirt, pointer at the 12 o'clock mark.",
     "snap fixture", "1 pointer ring p14735", 20, "10"),
    (40, "Pad-print scale", "Pad-print the temperature scale 1-5 on the pointer ring and let it flash off.",
     "pad printer", "", 45, "30"),
    (50, "Insert detent spring", "Set the detent spring into the slot beside the hub.", "spring tweezers",
     "1 detent spring p14736", 25, "20"),
    (60, "Drive grub screw", "Drive the grub screw into the side hole of the brass insert, leave it 1 mm proud.",
     "hex key", "1 M4 grub screw p14724", 15, "50"),
    (70, "Press centre cap", "Press the centre cap into the knob face.", "snap fixture",
     "1 centre cap p14737", 15, "40, 60"),
    (80, "Click test", "Turn the knob on the test spindle and count the detent clicks.", "test spindle",
     "", 40, "70"),
]

TDK6_PARAS = [
    "Mount dial shell: seat the dial shell in the dial fixture, face down. Tool: dial fixture. "
    "Part: 1 dial shell p14738 (base).",
    "Press brass insert: press the brass insert into the shell hub. Tool: insert press. "
    "Part: 1 brass insert p14734. After: 1.",
    "Insert scale disc: press the printed scale disc into the dial face recess. Tool: arbor press. "
    "Part: 1 scale disc p14739. After: 1.",
    "Fit detent springs: set both detent springs into the slots on either side of the hub. Tool: spring tweezers. "
    "Part: 2 detent springs p14736. After: 2.",
    "Close centre cap: press the centre cap over the hub until it snaps in. Tool: snap fixture. "
    "Part: 1 centre cap p14737. After: 3, 4.",
    "Set end stops: turn the dial to the left stop and check the stop lug engages. Tool: dial fixture. After: 5.",
    "Turning torque check: turn the dial through its range on the test shaft and read the turning torque. "
    "Tool: torque gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet TKN8"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Product family: towel warmer thermostat knob"
    for r, row in enumerate(TKN8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 28, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Thermostat dial knob TDK6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the scale discs in their sleeve until step 3, the print scratches easily.")
    for text in TDK6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind563"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tkn8-routing.xlsx")
    make_docx(DOCS / "tdk6-assembly.docx")
