"""Generate the Word and Excel documents of the blind226 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fhr2-routing.xlsx (openpyxl, one sheet, title rows and a step table with op codes, times in
seconds) and docs/frg8-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (bcl4) and the numbered plain text (ttc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FHR2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place base plate", "Put the cast base plate in the assembly nest.", "assembly nest",
     "1 base plate p7387 (base)", 15, ""),
    (20, "Screw in support rod", "Screw the support rod into the base plate.", "torque driver",
     "1 support rod p7388", 35, "10"),
    (30, "Fit ring collar", "Slide the collar onto the rod and lock it with the thumb screw.", "torque driver",
     "1 ring collar p7389; 1 M5 thumb screw p7380", 40, "20"),
    (40, "Bend holder arms", "Bend the four wire arms to the flask radius.", "bending jig",
     "4 wire arms p7390", 75, "10"),
    (50, "Weld arms to ring", "Spot-weld the four arms to the holder ring.", "spot welder",
     "1 holder ring p7391", 60, "40"),
    (60, "Bolt ring to collar", "Bolt the holder ring to the collar with two bolts.", "torque driver",
     "2 M4 bolts p7392", 30, "30; 50"),
    (70, "Coat arms", "Spray the arms with PTFE coating and let it flash off.", "spray gun",
     "1 PTFE coating p7393", 50, "60"),
    (80, "Load test", "Hang a filled 1 l flask in the holder and check for sag.", "test flask", "", 45, "70"),
]

FRG8_PARAS = [
    "Clamp ring blank: clamp the ring blank in the holding fixture. Tool: holding fixture. "
    "Part: 1 ring blank p7394 (base).",
    "Rivet boss arm: rivet the boss arm to the ring lug. Tool: rivet press. Part: 1 boss arm p7395. After: 1.",
    "Fit cork liner: press the cork liner into the ring groove. Tool: liner roller. "
    "Part: 1 cork liner p7396. After: 1.",
    "Insert wing screw: turn the wing screw into the boss arm thread. Tool: hex key. "
    "Part: 1 wing screw p7397. After: 2.",
    "Check ring bore: measure the inner bore of the lined ring. Tool: bore gauge. After: 3, 4.",
    "Engrave size mark: engrave the ring size on the boss arm. Tool: engraving pen. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: flask holder FHR2"])
    ws.append(["Rev. A, station 3"])
    ws.append([])
    for row in FHR2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Funnel ring FRG8 — assembly instruction", level=1)
    for text in FRG8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind226"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fhr2-routing.xlsx")
    make_docx(DOCS / "frg8-assembly.docx")
