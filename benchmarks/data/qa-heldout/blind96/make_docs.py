"""Generate the Excel and Word documents of the blind96 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psu6-routing.xlsx (openpyxl: a title row above a step table, step numbers 1-9,
`Std time (s)` as numbers, `Preceding ops`) and docs/cpn3-assembly.docx (python-docx: a heading,
a note line and numbered work-instruction paragraphs with After fields, no times).
The Markdown routing (bbh4) and the numbered plain-text instruction (aed8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSU6_HEADER = ("Step", "Operation", "Description", "Tooling", "Parts", "Std time (s)", "Preceding ops")
PSU6_ROWS = [
    (1, "Mount spring housing", "Set the spring housing on the assembly fixture, open end up.",
     "assembly fixture", "1 spring housing p8421 (base)", 25, ""),
    (2, "Grease guide rod", "Grease the guide rod over its whole length.",
     "grease gun", "1 guide rod p8422; 1 lithium grease p8423", 40, "1"),
    (3, "Fit lower spring seat", "Slide the lower spring seat over the guide rod into the housing.",
     "assembly fixture", "1 lower spring seat p8424", 30, "2"),
    (4, "Compress main springs", "Load the two main springs into the spring compressor and compress them.",
     "spring compressor", "2 main springs p8425", 120, "1"),
    (5, "Insert spring stack", "Lower the compressed springs onto the lower seat in the housing.",
     "spring compressor", "", 90, "3, 4"),
    (6, "Fit upper seat and nut", "Put the upper spring seat on the springs and run the castle nut down.",
     "torque wrench", "1 upper spring seat p8426; 1 castle nut p8427", 60, "5"),
    (7, "Lock castle nut", "Push a split pin through the castle nut and the rod and bend the legs.",
     "split-pin pliers", "1 split pin p8410", 20, "6"),
    (8, "Mount end bracket", "Bolt the end bracket to the housing flange with four bolts.",
     "torque wrench", "1 end bracket p8428; 4 M12 hex bolts p8420", 75, "6"),
    (9, "Preload test", "Measure the spring preload on the test press and record it on the traveller.",
     "spring test press", "", 150, "7, 8"),
]

CPN3_PARAS = [
    "Clean pin bore: brush out the pin bore of the coupler knuckle. Tool: bore brush. "
    "Part: 1 coupler knuckle p8441 (base).",
    "Press wear bush: press the wear bush into the knuckle bore until it is flush. Tool: hydraulic press. "
    "Part: 1 wear bush p8442. After: 1.",
    "Grease coupler pin: coat the shank of the coupler pin with graphite grease. Tool: grease gun. "
    "Part: 1 coupler pin p8443, 1 graphite grease p8444. After: 1.",
    "Insert coupler pin: line up the knuckle with the coupler head lugs and drive the pin through. "
    "Tool: soft-face hammer. Part: 1 coupler head p8445. After: 2, 3.",
    "Bolt retainer plate: bolt the retainer plate over the pin head with two bolts. Tool: torque wrench. "
    "Part: 1 retainer plate p8446, 2 M12 hex bolts p8420. After: 4.",
    "Fit split pin: put the washer on the pin tail, push the split pin through and bend the legs. "
    "Tool: split-pin pliers. Part: 1 plain washer p8447, 1 split pin p8410. After: 4.",
    "Check knuckle swing: swing the knuckle through its full travel and check it with the gauge. "
    "Tool: knuckle gauge. After: 5, 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Pantograph spring unit PSU6 — routing sheet"])
    ws.append([])
    ws.append(list(PSU6_HEADER))
    for row in PSU6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 44, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Coupler pin CPN3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses when driving the pin.")
    for text in CPN3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind96"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "psu6-routing.xlsx")
    make_docx(DOCS / "cpn3-assembly.docx")
