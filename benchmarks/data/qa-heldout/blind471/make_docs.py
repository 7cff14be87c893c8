"""Generate the Word and Excel documents of the blind471 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bbr4-assembly.docx (python-docx: heading, a note paragraph, numbered List Number
paragraphs with Tool/Part/After, no times) and docs/hcs5-routing.xlsx (openpyxl: a title line
above a routing table with op codes 10-80, Time (s) and Preceding ops).
The Markdown table (cbr8) and the prose text (whs2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BBR4_PARAS = [
    "Mount roller tube: set the plastic roller tube on the roll fixture. Tool: roll fixture. "
    "Part: 1 roller tube p13207 (base).",
    "Insert bristle tufts: shoot the bristle tufts into the rows of holes in the tube. Tool: tufting gun. "
    "Part: 24 bristle tufts p13208. After: 1.",
    "Press bearings: press a ball bearing into each tube end. Tool: bearing press. "
    "Part: 2 ball bearings 608 p13203. After: 1.",
    "Fit drive cog: push the drive cog onto the drive end and lock it with the cog clip. Tool: circlip pliers. "
    "Part: 1 drive cog p13209, 1 cog clip p13211. After: 2, 3.",
    "Fit end caps: knock the two end caps over the bearings. Tool: rubber mallet. "
    "Part: 2 end caps p13204. After: 4.",
    "Runout check: spin the roll on the balancing stand and read the runout at both ends. Tool: balancing stand. "
    "After: 5.",
]

HCS5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cuff body", "Put the cuff body in the swivel fixture, hose side down.", "swivel fixture",
     "1 cuff body p13212 (base)", 15, ""),
    (20, "Fit O-rings", "Roll the two O-rings into the grooves of the swivel sleeve.", "O-ring cone",
     "2 O-rings p13210; 1 swivel sleeve p13213", 35, "10"),
    (30, "Grease O-rings", "Brush a thin film of silicone grease over both O-rings.", "grease brush",
     "1 silicone grease p13214", 20, "20"),
    (40, "Insert detent spring", "Set the detent spring into the pocket of the cuff body.", "spring hook",
     "1 detent spring p13215", 25, "10"),
    (50, "Press in sleeve", "Press the swivel sleeve into the cuff body until the detent clicks.", "arbor press",
     "", 30, "30; 40"),
    (60, "Fit retaining ring", "Snap the retaining ring into the sleeve groove.", "circlip pliers",
     "1 retaining ring p13216", 20, "50"),
    (70, "Screw clamp plate", "Fix the hose clamp plate with two screws.", "torque driver",
     "1 clamp plate p13217; 2 M4 screws p13206", 40, "60"),
    (80, "Leak test", "Plug the ends and run the pressure decay test.", "leak tester", "", 60, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bristle brush roll BBR4 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the tufting gun.")
    for text in BBR4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind471"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: hose cuff swivel HCS5"])
    ws.append([])
    for row in HCS5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bbr4-assembly.docx")
    make_xlsx(DOCS / "hcs5-routing.xlsx")
