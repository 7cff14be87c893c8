"""Generate the Excel and Word documents of the blind370 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbp8-routing.xlsx (openpyxl: a title row, a note row, then a step table with
op codes 10-70, times in seconds as numbers, a Preceding ops column) and
docs/qax3-assembly.docx (python-docx: a heading, a note paragraph and numbered paragraphs,
no times, After fields). The Markdown table (swx4) and the numbered plain text (abt5) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBP8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load brake holder", "Place the brake holder in the holder nest, pad seat up.", "holder nest",
     "1 brake holder p11526 (base)", 12, None),
    (20, "Press insert nut", "Press the M6 insert nut into the pocket at the back of the holder.", "insert press",
     "1 M6 insert nut p11527", 18, 10),
    (30, "Glue pad seat", "Apply a bead of contact adhesive around the pad seat.", "glue dispenser",
     "1 contact adhesive p11529", 30, 10),
    (40, "Seat brake pad", "Press the rubber brake pad into the glued seat and hold it until the adhesive grabs.",
     "pad press", "1 rubber brake pad p11528", 45, 30),
    (50, "Fit brake bolt", "Put the M8 brake bolt through the holder and the frame bracket and torque it.",
     "torque wrench", "1 M8 brake bolt p11530", 40, "20; 40"),
    (60, "Check pad height", "Measure the pad height above the wheel line with the height gauge.", "height gauge",
     None, 15, 50),
    (70, "Apply wear label", "Stick the wear-limit label on the side of the holder.", "label applicator",
     "1 wear label p11531", 10, 60),
]

QAX3_PARAS = [
    "Clamp axle shaft: clamp the hollow axle shaft in the shaft vise, head up. Tool: shaft vise. "
    "Part: 1 hollow axle shaft p11537 (base).",
    "Grease shaft thread: brush grease onto the thread at the shaft end. Tool: grease brush. "
    "Part: 1 bearing grease p11524. After: 1.",
    "Fit cam lever: set the cam lever into the slot in the shaft head. Tool: lever jig. "
    "Part: 1 cam lever p11538. After: 1.",
    "Drive lever pin: drive the lever pin through the shaft head and the cam. Tool: pin punch. "
    "Part: 1 lever pin p11539. After: 3.",
    "Run on axle nut: screw the axle nut onto the greased thread until it touches the stop. Tool: nut runner. "
    "Part: 1 axle nut p11525. After: 2, 4.",
    "Check clamping force: close the lever and read the clamping force on the force gauge. Tool: force gauge. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "HBP8"
    ws.append(["Routing sheet: heel brake pad HBP8"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Note: let the adhesive flash off for 20 s before the pad goes in."])
    ws.append([])
    for row in HBP8_ROWS:
        ws.append(list(row))
    for c in ws[4]:
        c.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 20, 62, 18, 30, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("QAX3 — skate quick-release axle", level=1)
    doc.add_paragraph("Note: keep grease off the cam faces.")
    for text in QAX3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind370"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hbp8-routing.xlsx")
    make_docx(DOCS / "qax3-assembly.docx")
