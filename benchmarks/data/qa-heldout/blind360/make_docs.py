"""Generate the Excel and Word documents of the blind360 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bdd64-routing.xlsx (openpyxl: a title and a note above a routing table with op codes,
times in seconds and preceding ops) and docs/gbs12-assembly.docx (python-docx: a heading and
numbered work-instruction paragraphs with tools, parts and predecessors, no times).
The Markdown table (vfm21) and the prose text (ecm58) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BDD64_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
BDD64_ROWS = [
    (10, "Clamp damper body", "Clamp the round damper body in the spigot fixture, stop ring up.",
     "spigot fixture", "1 damper body p11347 (base)", 15, None),
    (20, "Apply foam gasket", "Stick the foam gasket strip all round the inner stop ring.",
     "gasket roller", "1 foam gasket p11348", 45, "10"),
    (30, "Insert hinge shaft", "Push the hinge shaft through the two centre holes of the body.",
     "shaft pusher", "1 hinge shaft p11349", 25, "10"),
    (40, "Mount flaps", "Hang both butterfly flaps on the hinge shaft.",
     "flap jig", "2 damper flaps p11350", 50, "30"),
    (50, "Fit return springs", "Hook one torsion spring between each flap and the shaft.",
     "spring hook", "2 torsion springs p11351", 40, "40"),
    (60, "Rivet shaft ends", "Set a blind rivet through each shaft end to lock the shaft in the body.",
     "rivet gun", "2 blind rivets p11352", 30, "20; 50"),
    (70, "Flap swing check", "Open the flaps by hand and check that both close freely onto the gasket.",
     "opening gauge", None, 35, "60"),
    (80, "Apply type label", "Print the type label and stick it on the outside of the body.",
     "label printer", "1 type label p11353", 15, "70"),
]

GBS12_PARAS = [
    "Clamp shutter frame: clamp the square shutter frame in the frame fixture, face down. "
    "Tool: frame fixture. Part: 1 shutter frame p11358 (base).",
    "Fit foam gasket: stick the foam gasket along the stop edge of the frame. Tool: gasket roller. "
    "Part: 1 foam gasket p11348. After: 1.",
    "Hang louvre blades: clip the three louvre blades into the pivot holes of the frame. Tool: louvre jig. "
    "Part: 3 louvre blades p11359. After: 1.",
    "Rivet blade pivots: set a blind rivet through each end of every blade pivot. Tool: rivet gun. "
    "Part: 6 blind rivets p11352. After: 3.",
    "Adjust blade stops: bend the stop tabs so that every blade rests closed on the gasket. "
    "Tool: tab bending pliers. After: 2, 4.",
    "Swing test: blow air through the shutter and check that all blades open and fall closed again. "
    "Tool: air nozzle. After: 5.",
    "Apply type label: stick the type label on the frame rim. Tool: label printer. "
    "Part: 1 type label p11353. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "BDD64"
    ws.append(["Routing sheet: backdraft damper BDD64"])
    ws.append(["Butterfly damper for 100 mm fan outlets. Sheet 1 of 1."])
    ws.append([])
    ws.append(list(BDD64_HEADER))
    for row in BDD64_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Gravity backdraft shutter GBS12 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the louvre blades by their edges only.")
    for text in GBS12_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind360"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bdd64-routing.xlsx")
    make_docx(DOCS / "gbs12-assembly.docx")
