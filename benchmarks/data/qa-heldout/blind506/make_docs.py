"""Generate the Word and Excel documents of the blind506 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psc5-assembly.docx (python-docx: heading, a note, numbered paragraphs with After, no times) and
docs/sc41-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes 10-80, Time (s),
Preceding ops). The Markdown table (kw27) and the numbered text (swh3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSC5_PARAS = [
    "Seat cap body: place the pour cap body in the cap nest, lip towards the operator. Tool: cap nest. "
    "Part: 1 pour cap body p13790 (base).",
    "Press in gasket: press the silicone gasket into the rim groove all round. Tool: gasket pusher. "
    "Part: 1 silicone gasket p13783. After: 1.",
    "Fit strainer disc: drop the strainer disc into the neck of the cap, holes up. Tool: strainer tweezers. "
    "Part: 1 strainer disc p13791. After: 1.",
    "Insert drip ring: press the drip ring onto the pour lip until it clicks. Tool: arbor press. "
    "Part: 1 drip ring p13792. After: 3.",
    "Attach lid flap: hang the lid flap on the hinge and lock it with the spring clip. Tool: clip applicator. "
    "Part: 1 lid flap p13793, 1 spring clip p13784. After: 2, 4.",
    "Drip test: pour water through the cap and check that no drop runs down the lip. Tool: drip test rig. After: 5.",
]

SC41_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
SC41_ROWS = [
    (10, "Load cap shell", "Place the cap shell in the cap nest.", "cap nest", "1 cap shell p13786 (base)", 15, ""),
    (20, "Fit rim gasket", "Push the silicone gasket into the rim of the cap shell.", "gasket pusher",
     "1 silicone gasket p13783", 35, "10"),
    (30, "Insert vent insert", "Press the steam vent insert into the top hole of the shell.", "arbor press",
     "1 vent insert p13788", 25, "10"),
    (40, "Mount thumb tab", "Put the thumb tab on the hinge ears and slide the hinge pin through.", "hinge pliers",
     "1 thumb tab p13789; 1 hinge pin p13787", 40, "30"),
    (50, "Rivet hinge pin", "Close the end of the hinge pin with a brass rivet.", "rivet press",
     "1 brass rivet p13782", 30, "40"),
    (60, "Check vent flow", "Blow air through the vent and read the flow on the gauge.", "flow gauge", "", 20, "20; 50"),
    (70, "Laser mark lot code", "Laser-mark the lot code on the underside of the thumb tab.", "laser marker", "", 18, "60"),
    (80, "Final inspection", "Check the gasket seat and that the thumb tab swings freely.", "inspection lamp", "", 30,
     "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pour spout cap PSC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: food-contact parts, wear clean gloves.")
    for text in PSC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind506"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Spout cap SC41 — assembly routing"
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    ws.append(list(SC41_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in SC41_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind506"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "psc5-assembly.docx")
    make_xlsx(DOCS / "sc41-routing.xlsx")
