"""Generate the Word and Excel documents of the blind65 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cbx7-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/bsm9-routing.xlsx (openpyxl, one sheet, op codes 10-80,
times in seconds, a "Preceding ops" column). The Markdown table (ftr4) and the numbered
plain-text document (dcs5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CBX7_PARAS = [
    "Mount enclosure base: fix the enclosure base on the assembly fixture. Tool: assembly fixture. "
    "Part: 1 enclosure base p6440 (base).",
    "Fit DIN rail: screw the DIN rail to the back plate. Tool: torque driver. "
    "Part: 1 DIN rail p6441, 2 M5 screws p6447.",
    "Clip fuse holders: clip the four fuse holders onto the DIN rail and insert the string fuses. "
    "Tool: fuse insertion tool. Part: 4 fuse holders p6442, 4 string fuses p6443.",
    "Install MC4 connectors: screw the MC4 connectors into the bottom gland plate. Tool: MC4 spanner. "
    "Part: 8 MC4 connectors p6444.",
    "Wire strings: connect the wiring harness from the MC4 connectors to the fuse holders and tie it. "
    "Tool: crimp tool. Part: 1 wiring harness p6445, 6 cable ties p6403.",
    "Mount surge arrester: fasten the surge arrester next to the fuse holders. Tool: torque driver. "
    "Part: 1 surge arrester p6446.",
    "Close front cover: put the front cover on and tighten the cover screws. Tool: torque driver. "
    "Part: 1 front cover p6448.",
    "Insulation test: measure the insulation resistance of every string input. Tool: insulation tester.",
]

BSM9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load module housing", "Place the module housing in the housing nest.", "housing nest",
     "1 module housing p6420 (base)", 25, ""),
    (20, "Insert cell holders", "Press the two cell holders into the housing.", "cell press",
     "2 cell holders p6421", 40, "10"),
    (30, "Insert cells", "Press the cylindrical cells into the cell holders, polarity as marked.", "cell press",
     "16 lithium cells p6422", 180, "20"),
    (40, "Apply thermal pad", "Lay the thermal pad on the housing floor.", "pad applicator",
     "1 thermal pad p6423", 35, "10"),
    (50, "Weld busbars", "Laser-weld the busbars onto the cell terminals.", "laser welder",
     "4 busbars p6424", 150, "30; 40"),
    (60, "Mount BMS board", "Fix the BMS board on the busbar side with four screws.", "torque driver",
     "1 BMS board p6425; 4 M3 screws p6426", 60, "50"),
    (70, "Close lid", "Put the module lid on and drive in the six lid screws.", "torque driver",
     "1 module lid p6427; 6 M4 screws p6405", 50, "60"),
    (80, "End-of-line test", "Check module voltage and insulation resistance.", "insulation tester",
     "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("String combiner box CBX7 — assembly instruction", level=1)
    doc.add_paragraph("Note: work with the DC inputs disconnected.")
    for text in CBX7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind65"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BSM9"
    ws.append(["Routing sheet: battery module BSM9"])
    ws.append([])
    for row in BSM9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cbx7-assembly.docx")
    make_xlsx(DOCS / "bsm9-routing.xlsx")
