"""Generate the Word and Excel documents of the blind523 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cbl8-routing.xlsx (openpyxl, title line and a step table with op codes, times in seconds)
and docs/csl6-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (srl2) and the prose text (rhl5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CBL8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount caster fork", "Set the caster fork in the brake fixture.", "brake fixture",
     "1 caster fork p14067 (base)", 25, ""),
    (20, "Insert brake cam", "Push the brake cam into the fork head.", "arbor press", "1 brake cam p14068", 40, "10"),
    (30, "Fit brake shoe", "Place the brake shoe under the cam.", "brake fixture", "1 brake shoe p14069", 30, "20"),
    (40, "Hook return spring", "Hook the return spring between the cam and the fork.", "spring hook",
     "1 return spring p14071", 35, "20"),
    (50, "Press pedal pivot", "Press the pivot pin through the lock pedal and the fork.", "arbor press",
     "1 lock pedal p14070; 1 pivot pin p14064", 50, "10"),
    (60, "Bolt pedal bracket", "Drive the four M4 screws into the pedal bracket.", "torque driver",
     "4 M4 screws p14065", 60, "30; 40; 50"),
    (70, "Stick pedal label", "Stick the brake/release label on the pedal.", "label applicator",
     "1 pedal label p14072", 15, "60"),
    (80, "Brake hold test", "Load the wheel and check that the lock holds at test torque.", "brake test rig",
     "", 90, "70"),
]

CSL6_PARAS = [
    "Clamp swivel housing: clamp the swivel housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 swivel housing p14073 (base).",
    "Insert lock plunger: slide the lock plunger into the housing bore. Tool: plunger guide. "
    "Part: 1 lock plunger p14074. After: 1.",
    "Fit plunger spring: drop the compression spring onto the plunger. Tool: spring hook. "
    "Part: 1 compression spring p14062. After: 2.",
    "Press detent ring: press the detent ring onto the swivel stem. Tool: arbor press. "
    "Part: 1 detent ring p14075. After: 1.",
    "Snap retaining clips: snap the two retaining clips into the housing grooves. Tool: clip pliers. "
    "Part: 2 retaining clips p14076. After: 3, 4.",
    "Swivel lock check: turn the caster and check that the plunger locks in each detent. Tool: force gauge. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CBL8"
    ws.append(["Caster brake lock CBL8"])
    ws.append([])
    for row in CBL8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Caster swivel lock CSL6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves at this station.")
    for text in CSL6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind523"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cbl8-routing.xlsx")
    make_docx(DOCS / "csl6-assembly.docx")
