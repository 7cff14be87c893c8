"""Generate the Excel and Word documents of the blind529 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scv6-routing.xlsx (openpyxl, title rows above an op-coded step table, times in seconds,
branch after op 10 and join at op 50) and docs/bcv8-assembly.docx (python-docx, heading and numbered
paragraphs, no predecessors: document order, times in seconds and minutes).
The Markdown table (mdr3) and the numbered plain text (erm4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCV6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load insert body", "Place the insert body in the insert nest, inlet down.", "insert nest",
     "1 insert body p14173 (base)", 15, ""),
    (20, "Fit poppet", "Drop the poppet into the body so that it rests on the seat.", "poppet gripper",
     "1 poppet p14174", 20, "10"),
    (30, "Insert spring", "Set the compression spring over the poppet stem.", "spring loader",
     "1 compression spring p14175", 25, "20"),
    (40, "Fit O-rings", "Roll both O-rings into the outer grooves of the body.", "O-ring cone",
     "2 O-rings 14x2 p14176", 30, "10"),
    (50, "Press spring retainer", "Press the spring retainer into the body until it clicks.", "seal press",
     "1 spring retainer p14177", 35, "30; 40"),
    (60, "Leak test", "Pressurise from the outlet side at 16 bar and check for back-flow.", "leak test bench",
     "", 90, "50"),
    (70, "Laser mark", "Mark the flow arrow and the lot number on the body.", "laser marker", "", 20, "60"),
]

BCV8_PARAS = [
    "Load insert sleeve: place the insert sleeve in the insert nest. Tool: insert nest. "
    "Part: 1 insert sleeve p14178 (base). Time: 15 s.",
    "Drop check ball: let the check ball fall onto the sleeve seat. Tool: ball feeder. "
    "Part: 1 stainless check ball p14179. Time: 10 s.",
    "Insert spring: set the compression spring on top of the ball. Tool: spring loader. "
    "Part: 1 compression spring p14175. Time: 20 s.",
    "Crimp sleeve end: roll the sleeve rim over to hold the spring. Tool: crimping press. Time: 40 s.",
    "Fit O-ring: roll the O-ring into the groove below the crimp. Tool: O-ring cone. "
    "Part: 1 O-ring 14x2 p14176. Time: 25 s.",
    "Leak test: pressurise from the outlet side and check the ball holds. Tool: leak test bench. Time: 1.5 min.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SCV6"
    ws.append(["Routing sheet: spring check valve insert SCV6"])
    ws.append(["Brass insert for meter outlets, EN 13959 class EA."])
    ws.append([])
    for row in SCV6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ball check valve insert BCV8 — assembly instruction", level=1)
    doc.add_paragraph("Note: the steps are done in the order given, at one station.")
    for text in BCV8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind529"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scv6-routing.xlsx")
    make_docx(DOCS / "bcv8-assembly.docx")
