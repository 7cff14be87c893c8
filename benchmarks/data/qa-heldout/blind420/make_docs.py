"""Generate the Word and Excel documents of the blind420 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/csm4-routing.xlsx (openpyxl, a title row and a step table with op codes 10-70, times in seconds)
and docs/blc5-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (fbd7) and the prose text (sbb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CSM4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (10, "Seat socket housing", "Put the socket housing in the socket nest, mating face down.", "socket nest",
     "1 socket housing p12348 (base)", 15, None),
    (20, "Press charge contacts", "Press the three charge contacts into their housing bores.", "pin press",
     "3 charge contacts p12349", 35, "10"),
    (30, "Solder wire harness", "Solder the wire harness leads to the charge contact tails.", "soldering iron",
     "1 wire harness p12350", 70, "20"),
    (40, "Fit sealing gasket", "Lay the sealing gasket into the groove round the housing collar.", "gasket roller",
     "1 sealing gasket p12351", 25, "10"),
    (50, "Mount socket flange", "Set the socket flange over the gasket and drive in the four M5 screws.", "torque driver",
     "1 socket flange p12352; 4 M5 screws p12341", 45, "30; 40"),
    (60, "Clip dust cap", "Clip the hinged dust cap onto the flange lugs.", "snap fixture",
     "1 dust cap p12353", 20, "50"),
    (70, "Charge test", "Plug in the test charger and check voltage and current at each contact.", "charge tester",
     None, 60, "60"),
]

BLC5_PARAS = [
    "Clamp lock body: clamp the lock body in the lock fixture. Tool: lock fixture. "
    "Part: 1 lock body p12354 (base).",
    "Insert key cylinder: press the key cylinder into the lock body until it sits flush. Tool: arbor press. "
    "Part: 1 key cylinder p12355. After: 1.",
    "Fit latch bolt: slide the latch bolt with its return spring into the bolt channel. Tool: spring pliers. "
    "Part: 1 latch bolt p12356, 1 return spring p12357. After: 1.",
    "Grease latch bolt: brush lithium grease along the latch bolt. Tool: grease brush. After: 3.",
    "Screw cover plate: put the cover plate on the body and drive in the two M3 screws. Tool: torque driver. "
    "Part: 1 cover plate p12358, 2 M3 screws p12359. After: 2, 4.",
    "Key function check: turn the key both ways and check that the latch bolt retracts and springs back. "
    "Tool: test key. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CSM4"
    ws.append(["Charge socket module CSM4 — routing sheet"])
    ws.append([])
    for row in CSM4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 44, 10, 10)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Battery latch cylinder BLC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep grease off the key cylinder face.")
    for text in BLC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind420"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "csm4-routing.xlsx")
    make_docx(DOCS / "blc5-assembly.docx")
