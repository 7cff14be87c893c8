"""Generate the Word and Excel documents of the blind348 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bta64-assembly.docx (python-docx, heading, a note and Word-numbered paragraphs with
Tool/Part/Time/After fields, times in seconds and minutes) and docs/tib12-routing.xlsx (openpyxl,
a title row and a routing table with op codes 10-80, times in minutes, a Predecessors column).
The Markdown table (trb31) and the prose text (hbt7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BTA64_PARAS = [
    "Mount base bracket: clamp the base bracket in the tensioner fixture. Tool: tensioner fixture. "
    "Part: 1 base bracket p11151 (base). Time: 25 s.",
    "Insert pivot bushing: press the pivot bushing into the bracket eye. Tool: bearing press. "
    "Part: 1 pivot bushing p11152. Time: 40 s. After: 1.",
    "Hook torsion spring: set the torsion spring on the bracket hub with its short leg in the slot. "
    "Tool: spring hook. Part: 1 torsion spring p11153. Time: 1 min. After: 1.",
    "Fit tensioner arm: put the tensioner arm on the bushing over the spring and push the pivot bolt through. "
    "Tool: tensioner fixture. Part: 1 tensioner arm p11154, 1 pivot bolt p11155. Time: 50 s. After: 2, 3.",
    "Mount idler pulley: bolt the idler pulley to the free end of the arm. Tool: torque wrench. "
    "Part: 1 idler pulley p11156, 1 M8 hex bolt p11150. Time: 45 s. After: 4.",
    "Torque pivot bolt: tighten the pivot bolt to its final torque. Tool: torque wrench. Time: 30 s. After: 4.",
    "Preload check: swing the arm to its stop and read the spring preload. Tool: force gauge. "
    "Time: 1.5 min. After: 5, 6.",
]

TIB12_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"),
    (10, "Clamp idler tube", "Clamp the idler tube in the idler fixture", "idler fixture",
     "1 idler tube p11146 (base)", 0.5, None),
    (20, "Press bearing seats", "Press a bearing seat into each end of the tube", "bearing press",
     "2 bearing seats p11147", 1.5, "10"),
    (30, "Press ball bearings", "Press a ball bearing into each bearing seat", "bearing press",
     "2 deep-groove ball bearings p11140", 1.25, "20"),
    (40, "Insert idler axle", "Push the idler axle through both bearings", "axle guide",
     "1 idler axle p11148", 0.75, "30"),
    (50, "Fit retaining rings", "Snap a retaining ring into the groove at each end of the axle",
     "circlip pliers", "2 retaining rings p11141", 1, "40"),
    (60, "Mount end caps", "Tap the end caps onto both tube ends", "rubber mallet",
     "2 end caps p11149", 0.5, "50"),
    (70, "Tighten axle bolts", "Drive the axle bolts into the axle ends and tighten them", "torque wrench",
     "2 M8 hex bolts p11150", 0.75, "60"),
    (80, "Runout check", "Turn the idler by hand and read the runout at the tube centre", "dial gauge",
     None, 1, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Belt tensioner BTA64 — assembly instruction", level=1)
    doc.add_paragraph("Note: the torsion spring is preloaded; keep fingers clear of the arm.")
    for text in BTA64_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind348"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: treadmill idler bearing TIB12"])
    ws.append([])
    for row in TIB12_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind348"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bta64-assembly.docx")
    make_xlsx(DOCS / "tib12-routing.xlsx")
