"""Generate the Excel and Word documents of the blind393 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tgb7-routing.xlsx (openpyxl, two title lines above a routing table with op codes,
times in seconds, preceding ops) and docs/bwt3-work-instruction.docx (python-docx, a heading, a
note and Word-numbered paragraphs, no times). The Markdown table (bwu5) and the plain-text prose
document (tgc4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TGB7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load guide bar", "Place the thread guide bar in the bar nest, eyelet holes up.", "bar nest",
     "1 thread guide bar p11908 (base)", 15, ""),
    (20, "Press guide eyelets", "Press the four ceramic eyelets into the bar holes.", "arbor press",
     "4 ceramic eyelets p11909", 50, "10"),
    (30, "Hook take-up spring", "Hook the thread take-up spring onto the pin at the bar end.", "spring hook",
     "1 take-up spring p11910", 30, "10"),
    (40, "Mount guide plate", "Lay the guide plate on the bar and drive in the two screws.", "torque screwdriver",
     "1 guide plate p11911; 2 M3 screws p11905", 40, "20; 30"),
    (50, "Polish thread path", "Polish the edges of the thread path so no burr can catch the thread.",
     "polishing pen", "", 35, "40"),
    (60, "Clip thread cutter", "Clip the thread cutter blade onto the end of the bar.", "snap fixture",
     "1 thread cutter blade p11912", 20, "40"),
    (70, "Thread path check", "Pull a test thread through all guides and read the drag.", "thread tension gauge",
     "", 45, "50; 60"),
]

BWT3_PARAS = [
    "Mount tension stud: screw the tension stud into the base plate. Tool: torque screwdriver. "
    "Part: 1 base plate p11913 (base), 1 tension stud p11914.",
    "Fit tension discs: slide both tension discs onto the stud with the dished faces together. "
    "Tool: assembly mandrel. Part: 2 tension discs p11915. After: 1.",
    "Insert felt pad: lay the felt pad in the recess of the base plate. Tool: tweezers. "
    "Part: 1 felt pad p11916. After: 1.",
    "Set tension spring: place the tension spring over the discs. Tool: spring hook. "
    "Part: 1 tension spring p11917. After: 2.",
    "Screw on adjusting nut: turn the knurled adjusting nut onto the stud until it touches the spring. "
    "Tool: nut driver. Part: 1 knurled adjusting nut p11918. After: 3, 4.",
    "Adjust thread tension: pull a thread between the discs and turn the nut until the gauge reads 25 cN. "
    "Tool: thread tension gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: thread guide bar TGB7"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Line 3, thread guide cell. Revision C."
    for r, row in enumerate(TGB7_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 22, 40, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind393"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bobbin winder tension assembly BWT3 — work instruction", level=1)
    doc.add_paragraph("Note: keep the tension discs free of oil.")
    for text in BWT3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind393"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tgb7-routing.xlsx")
    make_docx(DOCS / "bwt3-work-instruction.docx")
