"""Generate the Excel and Word documents of the blind596 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tmj6-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes 10-70,
times in seconds, a Preceding ops column) and docs/baj7-assembly.docx (python-docx: a heading, a note
and numbered work-instruction paragraphs with After references, no times).
The Markdown table (hgm8) and the prose instruction (sgm2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TMJ6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
TMJ6_ROWS = [
    (10, "Load joint housing", "Clamp the cast joint housing in the joint fixture, pivot bore facing up.",
     "joint fixture", "1 joint housing p15280 (base)", 20, None),
    (20, "Press pivot bushing", "Press the pivot bushing into the housing bore until it sits flush.",
     "arbor press", "1 pivot bushing p15286", 35, 10),
    (30, "Stack friction washers", "Slide the four friction washers onto the pivot shaft, steel and bronze alternating.",
     "washer loading pin", "4 friction washers p15281; 1 pivot shaft p15282", 45, 10),
    (40, "Insert pivot shaft", "Push the pivot shaft with its washer stack through the bushing.",
     "arbor press", "", 50, "20; 30"),
    (50, "Load detent", "Drop the detent spring and then the two detent balls into the cross bore of the shaft.",
     "ball loader", "1 detent spring p15283; 2 detent balls p15284", 30, 40),
    (60, "Tighten shoulder screw", "Drive the M6 shoulder screw into the shaft end and torque it to 12 Nm.",
     "torque driver", "1 M6 shoulder screw p15285", 25, 50),
    (70, "Check swivel torque", "Swing the arm stub through its full range and log the holding torque.",
     "torque gauge", "", 60, 60),
]

BAJ7_PARAS = [
    "Fix hinge bracket: clamp the hinge bracket in the joint fixture, mounting face down. Tool: joint fixture. "
    "Part: 1 hinge bracket p15287 (base).",
    "Press hinge bushings: press the two hinge bushings into the bracket eyes. Tool: arbor press. "
    "Part: 2 hinge bushings p15289. After: 1.",
    "Hook breakaway springs: hook both breakaway springs onto the bracket lugs. Tool: spring hook. "
    "Part: 2 breakaway springs p15288. After: 1.",
    "Fit stop plate: lay two friction washers on the bushings and set the stop plate over them. Tool: alignment pin. "
    "Part: 1 stop plate p15290, 2 friction washers p15281. After: 2.",
    "Drive shoulder screws: drive the two M6 shoulder screws through the stop plate into the bracket and torque them. "
    "Tool: torque driver. Part: 2 M6 shoulder screws p15285. After: 3, 4.",
    "Breakaway test: push the joint past its detent on the test rig and check that it folds away and springs back. "
    "Tool: breakaway test rig. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TMJ6 routing"
    ws.append(["Routing sheet: truck mirror arm joint TMJ6"])
    ws.append(["Cell 4, mirror arm line. Grease the washers before stacking."])
    ws.append([])
    ws.append(list(TMJ6_HEADER))
    for row in TMJ6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 72, 20, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Breakaway arm joint BAJ7 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the bracket eyes before the bushings go in.")
    for text in BAJ7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind596"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tmj6-routing.xlsx")
    make_docx(DOCS / "baj7-assembly.docx")
