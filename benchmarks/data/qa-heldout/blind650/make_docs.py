"""Generate the Word and Excel documents of the blind650 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/smc38-routing.xlsx (openpyxl: a title row, a blank row and a step table with op codes 10-80,
Time (s), Preceding ops) and docs/tsc45-assembly.docx (python-docx: a heading, a note paragraph and
numbered work-instruction paragraphs with Tool/Part/After fields, no times).
The Markdown table (vch52) and the prose text (crc17) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SMC38_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
SMC38_ROWS = [
    (10, "Load motor hub", "Place the motor hub on the coupler nest, bore facing up.", "coupler nest",
     "1 motor hub p16188 (base)", 15, ""),
    (20, "Press drive bushing", "Press the bronze drive bushing into the hub bore until it bottoms.", "arbor press",
     "1 drive bushing p16189", 35, "10"),
    (30, "Tighten set screw", "Drive the set screw into the hub flank against the flat of the bushing.",
     "torque screwdriver", "1 M4 set screw p16192", 20, "20"),
    (40, "Insert spiral dog", "Insert the spiral drive dog into the slots of the hub.", "dog insertion jig",
     "1 spiral drive dog p16190", 30, "10"),
    (50, "Fit damper ring", "Stretch the rubber damper ring over the dog collar.", "ring cone",
     "1 rubber damper ring p16191", 25, "40"),
    (60, "Press retaining ring", "Press the retaining ring into the hub groove so that dog and bushing are locked.",
     "arbor press", "1 retaining ring p16193", 30, "30; 50"),
    (70, "Grease dog teeth", "Brush a thin film of grease onto the dog teeth.", "grease brush", "", 15, "60"),
    (80, "Slip torque test", "Turn the coupler on the test shaft up to the slip torque and record the value.",
     "torque test rig", "", 60, "70"),
]

TSC45_PARAS = [
    "Clamp coupler housing: clamp the twin coupler housing in the housing fixture. Tool: housing fixture. "
    "Part: 1 twin coupler housing p16194 (base).",
    "Press drive shafts: press both drive shafts into the housing bearings. Tool: arbor press. "
    "Part: 2 drive shafts p16195. After: 1.",
    "Lock shafts: drive one set screw into each shaft collar. Tool: torque screwdriver. "
    "Part: 2 M4 set screws p16192. After: 2.",
    "Insert idler gear: place the idler gear on its pin between the two shafts. Tool: gear tweezers. "
    "Part: 1 idler gear p16196. After: 1.",
    "Grease gear train: brush grease onto the idler gear and the shaft pinions. Tool: grease brush. After: 3, 4.",
    "Mount motor flange: set the motor flange on the housing and drive in the four screws. Tool: torque screwdriver. "
    "Part: 1 motor flange p16197, 4 M3 self-tapping screws p16185. After: 5.",
    "Spin test: turn both output shafts by hand and check that they run freely without play. "
    "Tool: spin test stand. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Spiral motor coupler SMC38"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    ws.append(list(SMC38_HEADER))
    for cell in ws[3]:
        cell.font = Font(bold=True)
    for row in SMC38_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind650"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Twin spiral coupler TSC45 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep grease off the flange faces.")
    for text in TSC45_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind650"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "smc38-routing.xlsx")
    make_docx(DOCS / "tsc45-assembly.docx")
