"""Generate the Excel and Word documents of the blind572 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dvc6-routing.xlsx (openpyxl: a title in A1, a note in A2, a routing table from row 4 with
op codes 10-90, `Time (s)` and `Preceding ops`) and docs/dvb5-assembly.docx (python-docx: a heading and
numbered work-instruction paragraphs with `After:` fields, no times).
The Markdown table (fbr4) and the prose text (fsh2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DVC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load clamp body", "Place the clamp body in the clamp nest, groove up.", "clamp nest",
     "1 clamp body p14887 (base)", 15, ""),
    (20, "Press dowel pins", "Press the two dowel pins into the jaw bores of the body.", "insert press",
     "2 dowel pins p14888", 35, "10"),
    (30, "Fit moving jaw", "Slide the moving jaw onto the dowel pins.", "soft-face mallet",
     "1 moving jaw p14889", 25, "20"),
    (40, "Grease knob thread", "Brush a thin film of grease into the knob thread of the body.", "grease brush",
     "1 thread grease p14892", 10, "10"),
    (50, "Screw in clamping knob", "Screw the clamping knob through the body into the moving jaw.",
     "torque screwdriver", "1 clamping knob p14890", 40, "30; 40"),
    (60, "Fasten base plate", "Fasten the clamp body to the base plate with the two cap screws.",
     "torque screwdriver", "1 base plate p14893; 2 M4 cap screws p14886", 45, "50"),
    (70, "Insert safety screw", "Turn the safety stop screw into the end of the groove.", "hex key 2.5 mm",
     "1 safety stop screw p14894", 20, "60"),
    (80, "Laser-mark serial", "Mark the serial number on the side of the base plate.", "laser marker",
     "", 30, "70"),
    (90, "Clamp function test", "Clamp a test dovetail bar and check that it holds without play.",
     "test dovetail bar", "", 60, "80"),
]

DVB5_PARAS = [
    "Clamp bar blank: clamp the aluminium dovetail bar in the bar fixture. Tool: bar fixture. "
    "Part: 1 dovetail bar p14898 (base).",
    "Press dowel pins: press the two dowel pins into the bar ends. Tool: insert press. "
    "Part: 2 dowel pins p14888. After: 1.",
    "Press threaded inserts: press the four brass inserts into the top face. Tool: insert press. "
    "Part: 4 brass inserts p14881. After: 1.",
    "Fit end stops: set an end stop block over each dowel pin and drive in the cap screws. Tool: torque screwdriver. "
    "Part: 2 end stop blocks p14899, 4 M4 cap screws p14886. After: 2, 3.",
    "Apply grip strip: peel the backing and stick the rubber grip strip along the top face. Tool: strip roller. "
    "Part: 1 rubber grip strip p14891. After: 4.",
    "Final inspection: check the dovetail profile over the full length with the dovetail gauge. Tool: dovetail gauge. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.cell(row=1, column=1, value="Dovetail clamp DVC6 - routing sheet")
    ws.cell(row=2, column=1, value="Note: check the clamp nest for chips before each batch.")
    for r, row in enumerate(DVC6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind572"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Dovetail bar DVB5 — assembly instruction", level=1)
    for text in DVB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind572"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dvc6-routing.xlsx")
    make_docx(DOCS / "dvb5-assembly.docx")
