"""Generate the Excel and Word documents of the blind326 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fbk8-routing.xlsx (openpyxl, a title row and a step table with op codes 10-80, times in
seconds) and docs/tgj6-assembly.docx (python-docx, heading and numbered paragraphs, no times and no
predecessors: document order). The Markdown table (pgj4) and the numbered text (sfb3) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FBK8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load block blank", "Put the finger block blank in the block nest, pad face up.", "block nest",
     "1 finger block blank p10787 (base)", 15, ""),
    (20, "Press threaded inserts", "Press the two threaded inserts into the mounting face.", "arbor press",
     "2 threaded inserts p10788", 30, "10"),
    (30, "Fit gripper pad", "Lay the polyurethane gripper pad into the pad pocket.", "pad applicator",
     "1 polyurethane gripper pad p10789", 40, "10"),
    (40, "Screw clamp plate", "Put the clamp plate over the pad and drive in the two screws.", "torque driver",
     "1 clamp plate p10790; 2 M4 socket screws p10785", 35, "30"),
    (50, "Press dowel pins", "Press the two dowel pins into the mounting face.", "arbor press",
     "2 dowel pins p10786", 20, "20"),
    (60, "Mount sensor magnet", "Glue the sensor magnet into the side slot for the position sensor.",
     "magnet setting tool", "1 sensor magnet p10791", 25, "40, 50"),
    (70, "Laser mark ID", "Mark the block ID and the date code on the side face.", "laser marker", "", 50, "60"),
    (80, "Final inspection", "Check the pad height and the pin positions.", "height gauge", "", 45, "70"),
]

TGJ6_PARAS = [
    "Mount housing: clamp the gripper housing in the jaw fixture. Tool: jaw fixture. "
    "Part: 1 gripper housing p10792 (base).",
    "Press cam pin: press the cam pin through the housing cross bore. Tool: arbor press. "
    "Part: 1 cam pin p10793.",
    "Fit toggle jaws: hang both toggle jaws on the cam pin. Tool: jaw fixture. Part: 2 toggle jaws p10794.",
    "Install wiper seal: push the wiper seal into the rod groove of the housing. Tool: seal installer. "
    "Part: 1 wiper seal p10795.",
    "Screw end cap: put the end cap on the housing and drive in the four screws. Tool: torque driver. "
    "Part: 1 end cap p10796, 4 M4 socket screws p10785.",
    "Function test: cycle the jaws on air and check the opening angle. Tool: angle gauge.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "FBK8"
    ws.append(["Sensor finger block FBK8"])
    for row in FBK8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Toggle gripper jaw TGJ6 — assembly instruction", level=1)
    for text in TGJ6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind326"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fbk8-routing.xlsx")
    make_docx(DOCS / "tgj6-assembly.docx")
