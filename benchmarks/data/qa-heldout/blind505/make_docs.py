"""Generate the Word and Excel documents of the blind505 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tgr9-assembly.docx (python-docx: heading, a note, Word-numbered paragraphs, no times) and
docs/cgb4-routing.xlsx (openpyxl: title row, a step table with times in minutes as numbers).
The Markdown table (vgw2) and the prose text (ugw6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TGR9_PARAS = [
    "Clamp guide bracket: clamp the galvanised guide bracket in the bracket jig. Tool: bracket jig. "
    "Part: 1 guide bracket p13771 (base).",
    "Press roller bushings: press a bronze bushing into the bore of each nylon guide roller. Tool: bearing press. "
    "Part: 2 nylon guide rollers p13772, 2 bronze bushings p13773. After: 1.",
    "Drive in roller pins: drive the two roller pins into the bracket arms. Tool: pin punch. "
    "Part: 2 roller pins p13774. After: 1.",
    "Mount rollers: slide one roller onto each pin with the bracket still in the jig. Tool: bracket jig. After: 2, 3.",
    "Fit circlips: snap a circlip into the groove at each pin end. Tool: circlip pliers. "
    "Part: 2 circlips p13775. After: 4.",
    "Bolt adjusting plate: bolt the slotted adjusting plate to the bracket back with the two hex bolts. "
    "Tool: torque wrench. Part: 1 slotted adjusting plate p13776, 2 M8 hex bolts p13777. After: 5.",
    "Check roller gap: pass a gate profile sample between the rollers and check the running gap. "
    "Tool: feeler gauge. After: 6.",
]

CGB4_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "After")
CGB4_ROWS = [
    (1, "Clamp carriage housing", "Clamp the cast carriage housing upside down in the carriage fixture",
     "carriage fixture", "1 carriage housing p13778 (base)", 0.5, None),
    (2, "Press roller bearings", "Press one sealed ball bearing into each polyamide roller", "bearing press",
     "4 polyamide rollers p13779; 4 sealed ball bearings p13761", 2, "1"),
    (3, "Fit grease nipple", "Screw the grease nipple into the top of the housing", "nipple socket",
     "1 grease nipple p13770", 0.5, "1"),
    (4, "Bolt roller axles", "Set the rollers in the housing cheeks, push an axle bolt through each and torque its lock nut",
     "torque wrench", "4 M12 axle bolts p13763; 4 M12 lock nuts p13766", 2.5, "2; 3"),
    (5, "Grease rollers", "Pump grease through the nipple until it shows at all four rollers", "grease gun",
     None, 1, "4"),
    (6, "Roll test", "Run the carriage along a length of test rail and check that all rollers turn", "test rail",
     None, 2, "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Overhead track guide TGR9 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the galvanised brackets.")
    for text in TGR9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind505"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Cantilever gate roller carriage CGB4"
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(CGB4_HEADER))
    for row in CGB4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 70, 18, 50, 14, 10)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tgr9-assembly.docx")
    make_xlsx(DOCS / "cgb4-routing.xlsx")
