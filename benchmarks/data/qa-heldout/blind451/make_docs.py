"""Generate the Word and Excel documents of the blind451 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/btn3-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/gln9-routing.xlsx (openpyxl, a title row, then a step table with times in seconds as numbers).
The Markdown table (rtn2) and the numbered plain-text instruction (sgn5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BTN3_PARAS = [
    "Clamp flex core: clamp the flexible copper core in the bending fixture. Tool: bending fixture. "
    "Part: 1 flex core p12871 (base).",
    "Press torch head: press the torch head onto the front end of the flex core. Tool: arbor press. "
    "Part: 1 torch head p12872. After: 1.",
    "Pull silicone jacket: pull the silicone jacket over the flex core. Tool: sleeve expander. "
    "Part: 1 silicone jacket p12873. After: 1.",
    "Fit rear adapter: screw the rear adapter onto the core end and lock it with two set screws. Tool: hex key. "
    "Part: 1 rear adapter p12874, 2 set screws M4 p12866. After: 2, 3.",
    "Bend test: bend the neck to 60 degrees in the bending fixture and back, three times. Tool: bending fixture. "
    "After: 4.",
    "Gas flow test: blow argon through the neck and read the flow at the head. Tool: flow meter. After: 5.",
]

GLN9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Clamp lens body", "Clamp the gas lens body in the soft jaw vice", "soft jaw vice",
     "1 gas lens body p12875 (base)", 20, None),
    (2, "Press mesh screens", "Press the three mesh screens into the lens body", "arbor press",
     "3 mesh screens p12876", 45, "1"),
    (3, "Fit O-ring", "Roll the O-ring into the groove of the lens body", "O-ring pick",
     "1 O-ring p12870", 15, "1"),
    (4, "Place gasket", "Lay the insulating gasket on the lens shoulder", "gasket tweezers",
     "1 insulating gasket p12877", 20, "3"),
    (5, "Screw on cup", "Thread the alumina cup onto the gas lens and tighten it", "torque wrench",
     "1 alumina cup p12878", 30, "2; 4"),
    (6, "Argon flow test", "Run argon through the lens and read the flow meter", "flow meter", None, 60, "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bendable TIG torch neck BTN3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the flex core.")
    for text in BTN3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind451"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "GLN9"
    ws.append(["Routing sheet: TIG gas lens nozzle GLN9"])
    ws.append([])
    for row in GLN9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 50, 18, 32, 9, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "btn3-assembly.docx")
    make_xlsx(DOCS / "gln9-routing.xlsx")
