"""Generate the Excel and Word documents of the blind396 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tdk9-routing.xlsx (openpyxl: a merged title row naming the product, op codes 10-80,
times in seconds as numbers, preceding ops by op code) and docs/tdp7-assembly.docx (python-docx:
a heading, a note and Word-numbered paragraphs, no times, predecessors as "After:").
The Markdown table (ahm6) and the numbered plain-text instruction (hgc3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TDK9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
TDK9_ROWS = [
    (10, "Load dial base", "Place the dial base in the dial nest, bore facing up.", "dial nest",
     "1 dial base p11947 (base)", 15, None),
    (20, "Insert potentiometer", "Push the rotary potentiometer into the bore of the base.", "pot insertion tool",
     "1 rotary potentiometer p11948", 35, "10"),
    (30, "Solder leads", "Solder the three potentiometer leads to the terminal strip.", "soldering iron",
     "1 terminal strip p11949", 90, "20"),
    (40, "Fit detent spring", "Set the detent spring into the pocket beside the bore.", "spring tweezers",
     "1 detent spring p11952", 25, "10"),
    (50, "Press dial shaft", "Press the dial shaft onto the potentiometer spindle.", "arbor press",
     "1 dial shaft p11950", 30, "30; 40"),
    (60, "Fit knob cap", "Put the knob cap on the shaft and tighten the set screw.", "torque driver",
     "1 knob cap p11951; 1 set screw p11953", 40, "50"),
    (70, "Print scale", "Pad-print the temperature scale on the rim of the cap.", "pad printer",
     "", 60, "60"),
    (80, "Rotation check", "Turn the dial from end stop to end stop and check the resistance curve.", "ohmmeter",
     "", 45, "70"),
]

TDP7_PARAS = [
    "Mount panel frame: clamp the panel frame in the panel fixture, front face down. Tool: panel fixture. "
    "Part: 1 panel frame p11958 (base).",
    "Insert indicator LED: push the indicator LED into the small window of the frame. Tool: ESD tweezers. "
    "Part: 1 indicator LED p11959. After: 1.",
    "Fit detent spring: set the detent spring behind the dial opening. Tool: spring tweezers. "
    "Part: 1 detent spring p11952. After: 1.",
    "Solder LED wires: solder the two LED wires to the panel board. Tool: soldering iron. After: 2.",
    "Snap dial ring: snap the dial ring into the opening over the detent spring. Tool: snap fixture. "
    "Part: 1 dial ring p11943. After: 3.",
    "Lock dial ring: tighten the set screw that locks the dial ring. Tool: hex key. "
    "Part: 1 set screw p11953. After: 4, 5.",
    "Function check: turn the dial through every detent and watch the LED switch on and off. "
    "Tool: test power supply. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Thermostat dial knob TDK9 (rev. C)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(TDK9_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in TDK9_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 66, 20, 42, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Thermostat dial panel TDP7 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the indicator LED with ESD protection.")
    for text in TDP7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind396"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tdk9-routing.xlsx")
    make_docx(DOCS / "tdp7-assembly.docx")
