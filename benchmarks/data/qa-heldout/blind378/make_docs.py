"""Generate the Excel and Word documents of the blind378 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tej4-routing.xlsx (openpyxl: sheet "TEJ4", a title row and a note row above the step table,
op codes 10-80, `Preceding ops`, `Time (s)`) and docs/ejy7-assembly.docx (python-docx: heading, a note
paragraph, numbered work-instruction paragraphs in Word's List Number style, `After:` fields, no times).
The Markdown table (pdx5) and the prose text (pck8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TEJ4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load ejector body", "Place the ejector body in the nest fixture.", "nest fixture",
     "1 ejector body p11647 (base)", 15, None),
    (20, "Insert ejector rod", "Push the ejector rod through the body guide until it clicks.", "arbor press",
     "1 ejector rod p11648", 35, "10"),
    (30, "Fit ejector spring", "Slide the ejector spring onto the rod.", "spring guide",
     "1 ejector spring p11649", 20, "20"),
    (40, "Mount sleeve", "Snap the ejector sleeve over the tip cone.", "snap fixture",
     "1 ejector sleeve p11650", 30, "10"),
    (50, "Attach ejector button", "Fit the ejector button on the rod top and lock it with the set screw.",
     "torque screwdriver", "1 ejector button p11651; 1 M2 set screw p11645", 40, "30"),
    (60, "Couple sleeve to rod", "Hook the sleeve lug into the rod coupling and push both clips on.", "clip pliers",
     "2 coupling clips p11652", 25, "40; 50"),
    (70, "Apply lot label", "Print the lot label and stick it on the body.", "label printer",
     "1 lot label p11653", 15, "60"),
    (80, "Ejection force test", "Eject a tip ten times on the force gauge and record the peak force.", "force gauge",
     None, 60, "70"),
]

EJY7_PARAS = [
    "Mount yoke frame: clamp the yoke frame in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 yoke frame p11654 (base).",
    "Press guide bushings: press both guide bushings into the yoke frame. Tool: arbor press. "
    "Part: 2 guide bushings p11655. After: 1.",
    "Insert ejector springs: set one ejector spring on each guide post. Tool: spring guide. "
    "Part: 2 ejector springs p11649. After: 1.",
    "Mount ejector plate: lay the ejector plate over the bushings and the springs. Tool: assembly fixture. "
    "Part: 1 ejector plate p11656. After: 2, 3.",
    "Screw plate to frame: drive in the four pan-head screws to hold the plate. Tool: torque screwdriver. "
    "Part: 4 M2 pan-head screws p11657. After: 4.",
    "Function check: press the plate down on a full tip rack and check that all eight channels eject. "
    "Tool: tip rack gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TEJ4"
    ws.append(["Routing sheet: tip ejector sleeve TEJ4"])
    ws.append(["Note: check the ejector rod for burrs before loading."])
    for row in TEJ4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Multichannel ejector yoke EJY7 — assembly instruction", level=1)
    doc.add_paragraph("Note: the yoke is shared by the 8-channel pipette head; handle the plate by its edges.")
    for text in EJY7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind378"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tej4-routing.xlsx")
    make_docx(DOCS / "ejy7-assembly.docx")
