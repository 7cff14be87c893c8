"""Generate the Word and Excel documents of the blind254 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qrh2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/msd6-routing.xlsx (openpyxl, one sheet, a title row and a
step table, times in minutes, After column). The Markdown table (qam5) and the CSV routing sheet
(fps7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QRH2_PARAS = [
    "Seat hub base: place the hub base on the shaft jig. Tool: shaft jig. Part: 1 hub base p4494 (base).",
    "Insert locking springs: press the three locking springs into the pockets of the hub base. "
    "Tool: grommet pliers. Part: 3 locking springs p4495.",
    "Fit release collar: slide the release collar down over the springs. Tool: shaft jig. "
    "Part: 1 release collar p4496.",
    "Drive set screws: drive the two set screws through the collar into the hub base. Tool: torque driver. "
    "Part: 2 M3 screws p4486.",
    "Snap retaining clip: snap the retaining clip into the collar groove. Tool: circlip pliers. "
    "Part: 1 retaining clip p4497.",
    "Release check: lock and release a test prop ten times and check it seats every time. "
    "Tool: test prop gauge.",
]

MSD6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Lay damper plate", "Lay the carbon damper plate in the plate fixture", "plate fixture",
     "1 damper plate p4498 (base)", 0.5, None),
    (2, "Press damper balls", "Press the four rubber damper balls into the plate corners", "grommet pliers",
     "4 rubber damper balls p4499", 1.5, "1"),
    (3, "Fit top plate", "Set the top plate onto the damper balls", "plate fixture",
     "1 top plate p4484", 1, "2"),
    (4, "Screw top plate", "Drive the four screws through the top plate into the standoffs", "torque driver",
     "4 M3 screws p4486", 2, "3"),
    (5, "Flex check", "Press on the top plate and check that it springs back evenly", "flex gauge",
     None, 0.5, "4"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Quick-release prop hub QRH2 — assembly instruction", level=1)
    doc.add_paragraph("Work in the order given.")
    for text in QRH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind254"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "MSD6"
    ws.append(["Routing: motor soft-mount damper MSD6"])
    ws.append([])
    for row in MSD6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "qrh2-assembly.docx")
    make_xlsx(DOCS / "msd6-routing.xlsx")
