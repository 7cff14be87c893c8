"""Generate the Word and Excel documents of the blind469 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fsb6-assembly.docx (python-docx: heading and numbered paragraphs with After fields, no times) and
docs/twa5-routing.xlsx (openpyxl: one sheet, a title row and an op-code step table, times in seconds).
The Markdown table (ksb3) and the prose text (sla2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FSB6_PARAS = [
    "Clamp long leg: clamp the long leg in the bracket fixture, hinge end out. Tool: bracket fixture. "
    "Part: 1 long leg p13173 (base).",
    "Rivet hinge: set the short leg on the long leg and press the hinge rivet through both. Tool: rivet press. "
    "Part: 1 short leg p13174, 1 hinge rivet p13175. After: 1.",
    "Hook lock spring: hook the lock spring between the two legs. Tool: spring hook. "
    "Part: 1 lock spring p13176. After: 2.",
    "Insert release lever: push the release lever into the slot of the short leg. Tool: rubber mallet. "
    "Part: 1 release lever p13177. After: 2.",
    "Screw lever stop: fix the lever stop with two hex screws. Tool: torque driver. "
    "Part: 2 hex screws M6 p13163. After: 3, 4.",
    "Grease hinge: put one drop of grease on the hinge rivet. Tool: grease gun. After: 5.",
    "Apply anti-slip pad: stick the anti-slip pad on the short leg and roll it flat. Tool: hand roller. "
    "Part: 1 anti-slip pad p13165. After: 5.",
    "Fold test: fold and open the bracket ten times and check that the lock engages. Tool: load test rig. "
    "After: 6, 7.",
]

TWA5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load toggle channel", "Load the steel toggle channel into the assembly nest", "assembly nest",
     "1 toggle channel p13167 (base)", 15, None),
    (20, "Insert pivot pin", "Insert the pivot pin through the channel and the strap holes", "pin press",
     "1 pivot pin p13168", 12, "10"),
    (30, "Crimp plastic straps", "Crimp the two plastic straps onto the channel ends", "crimping pliers",
     "2 plastic straps p13169", 18, "10"),
    (40, "Fit cap collar", "Slide the cap collar over the straps until it snaps", None,
     "1 cap collar p13170", 9, "30"),
    (50, "Screw in machine bolt", "Screw the machine bolt through the collar into the channel thread",
     "torque driver", "1 machine bolt M6 p13171", 14, "20, 40"),
    (60, "Pull test", "Pull the bolt with 500 N on the pull tester and check that the channel holds",
     "pull tester", None, 20, "50"),
    (70, "Bag anchor", "Put the anchor and one flat washer into a bag and seal it", "bag sealer",
     "1 flat washer M8 p13172", 10, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Folding shelf bracket FSB6 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the rivet press setting before the shift.")
    for text in FSB6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind469"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Toggle wall anchor TWA5"
    for r, row in enumerate(TWA5_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fsb6-assembly.docx")
    make_xlsx(DOCS / "twa5-routing.xlsx")
