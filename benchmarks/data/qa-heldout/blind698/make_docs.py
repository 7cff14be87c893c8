"""Generate the Word and Excel documents of the blind698 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/brb8-routing.xlsx (openpyxl, a routing sheet with op codes, times in seconds and
preceding ops) and docs/kcb5-assembly.docx (python-docx, heading and numbered paragraphs, no
times, no predecessors: document order). The Markdown table (twd4) and the numbered text
instruction (wdx2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BRB8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp bracket plate", "Clamp the bracket plate in the bracket fixture", "bracket fixture",
     "1 bracket plate p16987 (base)", 20, ""),
    (20, "Press roller bushes", "Press a nylon bush into each end of the bunk roller", "arbor press",
     "1 bunk roller p16990; 2 nylon bushes p16988", 35, "10"),
    (30, "Insert roller axle", "Push the roller axle through the bracket cheeks and the roller", "soft mallet",
     "1 roller axle p16989", 45, "20"),
    (40, "Bolt swivel arm", "Bolt the swivel arm to the bracket plate and torque the nuts", "torque wrench",
     "1 swivel arm p16991; 2 M10 bolts p16995; 2 nylock nuts p16996", 60, "10"),
    (50, "Fit axle clips", "Snap an axle clip onto each end of the roller axle", "circlip pliers",
     "2 axle clips p16992", 25, "30"),
    (60, "Grease pivot", "Grease the swivel arm pivot through its nipple", "grease gun",
     "1 marine grease p16997", 15, "40; 50"),
    (70, "Final inspection", "Check that the roller turns freely and the arm swivels through its full range",
     "bracket gauge", "", 40, "60"),
]

KCB5_PARAS = [
    "Mount bracket base: clamp the keel bracket base in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 keel bracket base p16993 (base).",
    "Press roller bushes: press a nylon bush into each side of the keel roller. Tool: arbor press. "
    "Part: 1 keel roller p16994, 2 nylon bushes p16988.",
    "Insert roller axle: push the roller axle through the bracket base and the keel roller. Tool: soft mallet. "
    "Part: 1 roller axle p16989.",
    "Fit axle clips: snap an axle clip onto each end of the axle. Tool: circlip pliers. "
    "Part: 2 axle clips p16992.",
    "Bolt to cross-member: bolt the bracket base to the trailer cross-member clamp. Tool: torque wrench. "
    "Part: 4 M10 bolts p16995, 4 nylock nuts p16996.",
    "Check side play: measure the axial play of the roller between the cheeks. Tool: feeler gauge.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "BRB8"
    ws["A1"] = "Routing sheet: roller bunk bracket BRB8"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Swivel bunk bracket with 200 mm rubber-free roller. Line 4."
    for r, row in enumerate(BRB8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 50, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Keel carrier bracket KCB5 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only the M10 bolts from the galvanised bin.")
    for text in KCB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind698"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "brb8-routing.xlsx")
    make_docx(DOCS / "kcb5-assembly.docx")
