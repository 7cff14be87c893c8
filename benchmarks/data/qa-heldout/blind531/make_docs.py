"""Generate the Word and Excel documents of the blind531 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/zsp5-assembly.docx (python-docx: heading and numbered paragraphs, no After, so
document order; times mixed s / min) and docs/kcp8-routing.xlsx (openpyxl: one sheet, a title
row, then a step table with times in seconds as numbers and an After column).
The Markdown table (psw9) and the numbered text (clx7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ZSP5_PARAS = [
    "Clamp pedal body: clamp the pedal body in the body fixture, spindle bore up. Tool: body fixture. "
    "Part: 1 pedal body p14207 (base). Time: 25 s.",
    "Press outer bushing: press the bronze outer bushing into the spindle bore. Tool: arbor press. "
    "Part: 1 outer bushing p14208. Time: 50 s.",
    "Insert spindle: slide the spindle through the bushing until the shoulder stops. Tool: alignment mandrel. "
    "Part: 1 spindle p14209. Time: 1 min.",
    "Fit lip seal: drive the lip seal into the bore over the spindle. Tool: seal driver. "
    "Part: 1 lip seal p14203. Time: 35 s.",
    "Fasten end cap: fit the O-ring on the end cap and screw the cap into the outboard end. Tool: pin spanner. "
    "Part: 1 end cap p14210, 1 O-ring p14211. Time: 1.5 min.",
    "Check axial play: measure the axial play of the spindle with the dial gauge. Tool: dial gauge. Time: 45 s.",
]

KCP8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load adapter plate", "Place the aluminium adapter plate in the plate nest.", "plate nest",
     "1 adapter plate p14212 (base)", 15, ""),
    (2, "Press threaded inserts", "Press the three threaded inserts into the plate holes.", "insert press",
     "3 threaded inserts p14213", 40, "1"),
    (3, "Apply rubber pad", "Stick the rubber walking pad on the underside of the plate.", "pad roller",
     "1 rubber pad p14214", 25, "1"),
    (4, "Fit float washers", "Put one float washer over each threaded insert.", "assembly tweezers",
     "3 float washers p14215", 30, "2"),
    (5, "Mount cleat", "Set the cleat on the washers and drive in the three cleat bolts.", "torque wrench",
     "1 cleat p14216; 3 M5 cleat bolts p14205", 55, "3; 4"),
    (6, "Mark float angle", "Mark the float angle on the pad with the angle gauge.", "angle gauge", "", 20, "5"),
    (7, "Bag and label", "Put the plate in its bag and apply the bag label.", "label printer",
     "1 bag label p14217", 18, "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bushing spindle ZSP5 — assembly instruction", level=1)
    doc.add_paragraph("Note: bushings come pre-oiled; do not wipe them.")
    for text in ZSP5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind531"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "KCP8"
    ws.append(["Routing sheet: cleat adapter plate KCP8"])
    ws.append([])
    for row in KCP8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "zsp5-assembly.docx")
    make_xlsx(DOCS / "kcp8-routing.xlsx")
