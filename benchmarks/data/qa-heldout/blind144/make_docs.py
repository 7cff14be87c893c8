"""Generate the Excel and Word documents of the blind144 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/cwx27-routing.xlsx (openpyxl, one sheet, op codes 10-80, times in seconds) and
docs/glv53-assembly.docx (python-docx, heading and numbered paragraphs with After, no times).
The Markdown table (akp31) and the numbered text (tkq19) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CWX27_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load wheel hub", "Place the nylon wheel hub in the press nest.", "press nest",
     "1 wheel hub p5070 (base)", 15, ""),
    (20, "Press bearings", "Press the two ball bearings into the hub bore.", "arbor press",
     "2 ball bearings p5071", 35, "10"),
    (30, "Fit tread rings", "Stretch the two PU tread rings over the hub rims.", "tread spreader",
     "2 PU tread rings p5072", 45, "10"),
    (40, "Insert axle", "Push the axle through both bearings.", "arbor press",
     "1 axle p5073", 25, "20"),
    (50, "Load swivel balls", "Grease the fork race and set the steel balls in it.", "grease dispenser",
     "12 steel balls p5075", 40, "10"),
    (60, "Mount fork", "Set the caster fork over the wheel and fix the axle with two screws.", "torque driver",
     "1 caster fork p5076; 2 M6 hex screws p5060", 30, "30; 40; 50"),
    (70, "Press stem", "Press the stem with its grip ring into the fork top.", "arbor press",
     "1 stem p5077; 1 grip ring p5078", 20, "60"),
    (80, "Spin test", "Spin the wheel and check that it rolls and swivels freely.", "spin tester",
     "", 30, "70"),
]

GLV53_PARAS = [
    "Clamp outer tube: clamp the outer tube upright in the tube fixture. Tool: tube fixture. "
    "Part: 1 outer tube p5090 (base).",
    "Insert piston rod: push the piston rod with its piston into the outer tube. Tool: rod guide. "
    "Part: 1 piston rod p5091. After: 1.",
    "Grease rod seal: grease the lip of the rod seal. Tool: grease dispenser. "
    "Part: 1 rod seal p5092. After: 1.",
    "Press in rod seal: press the greased rod seal into the tube mouth over the rod. Tool: seal press. After: 2, 3.",
    "Charge nitrogen: fit the release valve and charge the cylinder with nitrogen through it. "
    "Tool: gas filling station. Part: 1 release valve p5093. After: 4.",
    "Mount release button: fit the release button bracket and drive in the two screws. Tool: torque driver. "
    "Part: 1 release button p5094, 2 M6 hex screws p5060. After: 5.",
    "Leak test: hold the charged cylinder in the leak tester and check for pressure loss. Tool: leak tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CWX27"
    ws.append(["Routing sheet: twin castor CWX27"])
    ws.append([])
    for row in CWX27_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Seat height cylinder GLV53 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses while charging the cylinder.")
    for text in GLV53_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind144"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cwx27-routing.xlsx")
    make_docx(DOCS / "glv53-assembly.docx")
