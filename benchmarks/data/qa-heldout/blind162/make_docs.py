"""Generate the Excel and Word documents of the blind162 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/flb9-routing.xlsx (openpyxl, a title row and a step table with op codes 10-80, times in
minutes) and docs/tls7-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order). The Markdown table (haj6) and the numbered text (drm5) are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FLB9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Load bracket", "Place the steel bracket in the bracket nest", "bracket nest",
     "1 steel bracket p9750 (base)", 0.5, ""),
    (20, "Set rivet nuts", "Set the four rivet nuts into the bracket holes", "rivet nut tool",
     "4 rivet nuts p9751", 1.5, "10"),
    (30, "Fit rubber bushings", "Press both rubber bushings into the pivot eyes", "bushing press",
     "2 rubber bushings p9752", 1, "10"),
    (40, "Mount pivot bolt", "Push the pivot bolt with its lock washer through the bushings and tighten it",
     "torque driver", "1 pivot bolt p9753; 1 lock washer p9754", 1, "30"),
    (50, "Attach lamp carrier", "Hang the lamp carrier on the pivot bolt and drive in the three screws",
     "torque driver", "1 lamp carrier p9755; 3 M4 screws p9745", 2, "20; 40"),
    (60, "Set aim screw", "Turn the aim screw into the carrier to the reference height", "hex key",
     "1 aim screw p9756", 0.5, "50"),
    (70, "Apply part label", "Print the part label and stick it on the bracket web", "label printer",
     "1 part label p9757", 0.25, "60"),
    (80, "Final inspection", "Check the aim height and the screw heads with the inspection gauge",
     "inspection gauge", "", 1, "70"),
]

TLS7_PARAS = [
    "Load socket body: place the socket body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 socket body p9760 (base).",
    "Insert contact springs: press the two contact springs into the socket slots. Tool: contact pliers. "
    "Part: 2 contact springs p9761.",
    "Fit seal ring: roll the seal ring into the groove of the socket collar. Tool: seal ring cone. "
    "Part: 1 seal ring p9762.",
    "Grease contacts: apply a dot of contact grease to each spring tip. Tool: grease dispenser.",
    "Clip bulb holder: snap the bulb holder into the socket body until both latches click. Tool: clip press. "
    "Part: 1 bulb holder p9763.",
    "Insert bulb: push the W5W bulb into the bulb holder. Tool: bulb gripper. Part: 1 W5W bulb p9764.",
    "Continuity test: check both contacts for continuity with the bulb lit. Tool: continuity tester.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: fog lamp bracket FLB9"])
    ws.append([])
    for row in FLB9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tail light socket TLS7 — assembly instruction", level=1)
    for text in TLS7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind162"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "flb9-routing.xlsx")
    make_docx(DOCS / "tls7-assembly.docx")
