"""Generate the Word and Excel documents of the blind682 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pmk2-assembly.docx (python-docx: a heading, a note paragraph and a step table with a
Predecessors column and no times) and docs/avw6-routing.xlsx (openpyxl: a title row, a blank row and
a routing table with op codes 10-70, times as text in seconds and minutes, Predecessors by op code).
The Markdown table (rfm7) and the numbered plain-text instruction (xbw3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PMK2_ROWS = [
    ("Step", "Operation", "Description", "Tool(s)", "Parts", "Predecessors"),
    ("1", "Load perch clamp", "Place the perch clamp in the perch fixture, mirror boss up.", "perch fixture",
     "1 perch clamp p16727 (base)", ""),
    ("2", "Drive thread insert", "Drive the M10 thread insert into the mirror boss until flush.", "insert driver",
     "1 M10 thread insert p16728", "1"),
    ("3", "Lay rubber liner", "Lay the rubber liner into the clamp bore, slit at the bottom.", "liner roller",
     "1 rubber liner p16729", "1"),
    ("4", "Close clamp cap", "Put the clamp cap over the liner and run in the two socket screws.", "torque driver",
     "1 clamp cap p16730; 2 M6 socket screws p16720", "3"),
    ("5", "Screw mirror adapter", "Coat the adapter thread with thread locker and screw it into the insert.",
     "torque wrench", "1 mirror adapter p16731; 1 thread locker p16732", "2; 4"),
    ("6", "Torque audit", "Check both clamp screws and the adapter with the click wrench and paint-mark them.",
     "torque wrench", "", "5"),
]

AVW6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time", "Predecessors"),
    (10, "Insert damper core", "Push the rubber damper core into the weight body.", "damper press",
     "1 weight body p16733 (base); 1 rubber damper core p16734", "50 s", ""),
    (20, "Press inner weight", "Press the steel inner weight into the damper core.", "arbor press",
     "1 inner weight p16735", "1 min", "10"),
    (30, "Dose thread locker", "Dose thread locker on the thread of the centre bolt.", "adhesive dispenser",
     "1 thread locker p16732", "15 s", "10"),
    (40, "Fit end cap", "Place the end cap over the face of the inner weight.", "cap fixture",
     "1 end cap p16737", "30 s", "20"),
    (50, "Screw centre bolt", "Drive the centre bolt through the end cap into the inner weight.", "torque driver",
     "1 M8 centre bolt p16736", "45 s", "30; 40"),
    (60, "Laser mark", "Mark the part number and lot on the weight body.", "laser marker", "", "40 s", "50"),
    (70, "Balance check", "Spin the weight on the balance arbor and check the runout.", "balance arbor", "",
     "1.5 min", "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Perch mirror mount PMK2 — assembly instruction", level=1)
    doc.add_paragraph("Note: tightening torques as on drawing PMK2-01; no cycle times studied yet.")
    table = doc.add_table(rows=0, cols=len(PMK2_ROWS[0]))
    table.style = "Table Grid"
    for row in PMK2_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind682"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "AVW6"
    ws["A1"] = "Routing sheet — anti-vibration end weight AVW6"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(AVW6_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 58, 20, 52, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "pmk2-assembly.docx")
    make_xlsx(DOCS / "avw6-routing.xlsx")
