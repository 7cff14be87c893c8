"""Generate the Word and Excel documents of the blind493 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/shl7-routing.xlsx (openpyxl, a title line and a routing table with op codes 10-80,
times in seconds, a Predecessors column) and docs/pfb5-assembly.docx (python-docx, a heading, a
note paragraph and numbered paragraphs with After fields, no times).
The Markdown table (fpb3) and the prose text (rsl4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SHL7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp shift lever", "Clamp the forged shift lever in the lever fixture", "lever fixture",
     "1 shift lever p13569 (base)", 15, ""),
    (20, "Press lever bushing", "Press the lever bushing into the lever pivot eye", "arbor press",
     "1 lever bushing p13570", 35, "10"),
    (30, "Screw on rod ends", "Screw both rod ends onto the shift rod, left-hand thread at the lower end",
     "open-end wrench", "1 shift rod p13571; 2 rod ends p13572", 50, "10"),
    (40, "Set rod length", "Set 285 mm between the rod end centres and lock both jam nuts",
     "vernier caliper", "2 jam nuts p13573", 70, "30"),
    (50, "Connect rod to lever", "Bolt the upper rod end to the shift lever with the shoulder bolt and nyloc nut",
     "torque wrench", "1 shoulder bolt p13574; 1 nyloc nut p13575", 45, "20; 40"),
    (60, "Attach shifter arm", "Fix the lower rod end to the shifter arm with the flange bolt",
     "torque wrench", "1 shifter arm p13576; 1 M6 flange bolt p13577", 40, "50"),
    (70, "Grease pivots", "Grease the lever pivot and both rod end balls", "grease gun", "", 20, "60"),
    (80, "Check shift throw", "Move the lever through one full throw and read the travel on the throw gauge",
     "throw gauge", "", 30, "70"),
]

PFB5_PARAS = [
    "Clamp passenger bracket: clamp the passenger bracket in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 passenger bracket p13578 (base).",
    "Fit footpeg: set the footpeg into the bracket clevis and tap the pivot pin through. Tool: soft-face mallet. "
    "Part: 1 footpeg p13562, 1 pivot pin p13563. After: 1.",
    "Hook return spring: hook the return spring between the footpeg tang and the bracket. Tool: spring hook. "
    "Part: 1 return spring p13564. After: 2.",
    "Fit pin circlip: snap the circlip into the groove of the pivot pin. Tool: circlip pliers. "
    "Part: 1 circlip p13567. After: 3.",
    "Fit mounting bolts: put the two mounting bolts through the bracket and torque them to 25 N·m. "
    "Tool: torque wrench. Part: 2 M8 mounting bolts p13568. After: 1.",
    "Check peg fold: fold the footpeg up and down and check it returns to the gauge stop. Tool: return gauge. "
    "After: 4, 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Shifter linkage SHL7 - routing sheet"])
    ws.append([])
    for row in SHL7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Passenger footpeg bracket PFB5 - assembly instruction", level=1)
    doc.add_paragraph("Note: use the left-hand bracket fixture for left-side brackets.")
    for text in PFB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind493"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "shl7-routing.xlsx")
    make_docx(DOCS / "pfb5-assembly.docx")
