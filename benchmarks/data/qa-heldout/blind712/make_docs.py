"""Generate the Word and Excel documents of the blind712 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/phc83-routing.xlsx (openpyxl, one sheet with two title lines and an op-code step table, times in
seconds) and docs/pht27-instruction.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (qrp61) and the numbered plain text (qrl45) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PHC83_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load clamp housing", "Place the clamp housing in the housing nest, bore up.", "housing nest",
     "1 clamp housing p17226 (base)", 15, ""),
    (20, "Press rosette gear", "Press the rosette gear into the housing face.", "arbor press",
     "1 rosette gear p17227", 35, "10"),
    (30, "Grease bolt thread", "Put a thin bead of grease on the clamp bolt thread.", "grease dispenser",
     "", 20, "10"),
    (40, "Screw in clamp bolt", "Screw the clamp bolt into the housing until it is hand tight.", "torque wrench",
     "1 clamp bolt p17228", 40, "30"),
    (50, "Fit handle sleeve", "Push the handle sleeve over the bolt until the rosette engages.", "sleeve mandrel",
     "1 handle sleeve p17229", 30, "20; 40"),
    (60, "Mount end knob", "Put the end knob on the bolt and lock it with two M4 set screws.", "hex key set",
     "1 end knob p17230; 2 M4 set screws p17231", 45, "50"),
    (70, "Clamping torque test", "Clamp a test rod and check the clamping torque on the rig.", "torque test rig",
     "", 60, "60"),
]

PHT27_PARAS = [
    "Mount outer tube: clamp the outer handle tube in the tube vise. Tool: tube vise. "
    "Part: 1 outer handle tube p17235 (base).",
    "Insert inner tube: slide the inner tube into the outer tube as far as the stop. Tool: tube vise. "
    "Part: 1 inner tube p17236. After: 1.",
    "Press lever clamp ring: press the lever clamp ring onto the open end of the outer tube. Tool: arbor press. "
    "Part: 1 lever clamp ring p17237. After: 1.",
    "Lock lever pivot: snap the retaining clip onto the lever pivot pin. Tool: circlip pliers. "
    "Part: 1 retaining clip p17224. After: 2, 3.",
    "Fit foam grip: blow the foam grip over the inner tube with air. Tool: grip air gun. "
    "Part: 1 foam grip p17238. After: 4.",
    "Attach end cap: tap the end cap into the end of the inner tube. Tool: rubber mallet. "
    "Part: 1 end cap p17239. After: 5.",
    "Extension test: pull the handle out and lock it three times and check the lock holds the pull load. "
    "Tool: pull gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: pan handle clamp PHC83"])
    ws.append(["Clamp for 3/8 inch pan handles, rosette lock. Station 4."])
    ws.append([])
    for row in PHC83_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Telescopic pan handle PHT27 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the tube vise jaws are clean before you start.")
    for text in PHT27_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind712"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "phc83-routing.xlsx")
    make_docx(DOCS / "pht27-instruction.docx")
