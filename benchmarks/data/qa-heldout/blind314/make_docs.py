"""Generate the Word and Excel documents of the blind314 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hdc38-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: steps follow document order) and docs/slc27-routing.xlsx (openpyxl, a routing sheet
with op codes 10-70, times in seconds, branch after op 10 and join at op 40).
The Markdown table (rdc61) and the numbered plain text (tcl52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HDC38_PARAS = [
    "Clamp chuck body: clamp the keyed chuck body in the chuck fixture, nose down. Tool: chuck fixture. "
    "Part: 1 keyed chuck body p10594 (base).",
    "Insert jaws: insert the three hardened jaws into the jaw bores. Tool: jaw insertion gauge. "
    "Part: 3 hardened jaws p10595.",
    "Grease jaw guides: apply lithium grease to the jaw guides and the jaw threads. Tool: grease dispenser. "
    "Part: 1 lithium grease p10593.",
    "Press thrust bearing: press the thrust bearing onto the body shoulder. Tool: arbor press. "
    "Part: 1 thrust bearing p10582.",
    "Press gear ring: press the toothed gear ring over the nut until it seats. Tool: arbor press. "
    "Part: 1 gear ring p10596.",
    "Check jaw travel: open and close the jaws fully with the chuck key and check they run freely. "
    "Tool: chuck key.",
]

SLC27_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
SLC27_ROWS = [
    (10, "Load clutch hub", "Place the clutch hub in the hub nest, splines down.", "hub nest",
     "1 clutch hub p10586 (base)", 15, None),
    (20, "Stack friction discs", "Stack the friction discs on the hub over the stacking pin.", "disc stacking pin",
     "4 friction discs p10587", 50, "10"),
    (30, "Insert steel balls", "Feed the steel balls into the detent pockets of the hub.", "ball feeder",
     "6 steel balls p10588", 35, "10"),
    (40, "Press pressure plate", "Press the pressure plate onto the disc stack.", "arbor press",
     "1 pressure plate p10589", 40, "20; 30"),
    (50, "Set clutch spring", "Compress the clutch spring and set it on the pressure plate.", "spring compressor",
     "1 clutch spring p10590", 45, "40"),
    (60, "Fit adjusting ring", "Screw on the adjusting ring and drive in the three locking screws.", "torque driver",
     "1 adjusting ring p10591; 3 M4 screws p10592", 55, "50"),
    (70, "Slip torque test", "Run the clutch on the test bench and record the slip torque.", "torque test bench",
     None, 60, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Keyed drill chuck HDC38 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses at the press.")
    for text in HDC38_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind314"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SLC27"
    ws.append(["Routing sheet: gearbox slip clutch SLC27"])
    ws.append([])
    ws.append(list(SLC27_HEADER))
    for row in SLC27_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hdc38-assembly.docx")
    make_xlsx(DOCS / "slc27-routing.xlsx")
