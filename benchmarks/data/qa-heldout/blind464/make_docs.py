"""Generate the Word and Excel documents of the blind464 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crh8-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes 10-60,
times in seconds, a Preceding ops column) and docs/twj3-assembly.docx (python-docx: a heading, a note
paragraph and a step table with step numbers and a Predecessors column, no times).
The Markdown table (tjw5) and the numbered plain-text instruction (fch6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRH8_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
CRH8_ROWS = [
    (10, "Clamp crank arm", "Clamp the steel crank arm in the handle fixture, bore side up.", "handle fixture",
     "1 crank arm p13090 (base)", 15, None),
    (20, "Fit grip sleeve", "Slide the plastic grip sleeve over the grip pin.", "arbor press",
     "1 grip pin p13091; 1 grip sleeve p13092", 35, 10),
    (30, "Rivet grip pin", "Set the grip pin in the arm eye and rivet over its end.", "riveting machine",
     None, 25, 20),
    (40, "Press drive socket", "Press the hex drive socket into the bore of the crank arm.", "arbor press",
     "1 hex drive socket p13093", 40, 10),
    (50, "Pin drive socket", "Drive a roll pin through the arm and the socket.", "pin punch",
     "1 roll pin p13089", 20, 40),
    (60, "Check socket fit", "Put the handle on the spindle gauge, turn the grip and check the socket for play.",
     "spindle gauge", None, 30, "30; 50"),
]

TWJ3_HEADER = ("Step", "Operation", "Description", "Tools", "Parts", "Predecessors")
TWJ3_ROWS = [
    ("1", "Clamp twin fork", "Clamp the twin wheel fork in the fork fixture, crown down.", "fork fixture",
     "1 twin wheel fork p13098 (base)", ""),
    ("2", "Press wheel bearings", "Press two ball bearings into the hub of each jack wheel.", "bearing press",
     "2 jack wheels p13083; 4 ball bearings p13084", "1"),
    ("3", "Fit spacer tube", "Tap the spacer tube into the fork crown between the legs.", "rubber mallet",
     "1 spacer tube p13099", "1"),
    ("4", "Mount wheels", "Set one wheel on each side of the spacer and drive the axle bolt through fork, wheels "
     "and spacer.", "rubber mallet", "1 axle bolt p13086", "2; 3"),
    ("5", "Bolt mounting plate", "Bolt the fork to the jack mounting plate and torque both bolts.", "torque wrench",
     "2 M10 hex bolts p13087", "4"),
    ("6", "Spin check", "Spin both wheels by hand and check for wobble and bearing noise.", "dial gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "CRH8 routing"
    ws.append(["Routing sheet: crank handle CRH8"])
    ws.append(["Handle cell, station 4. Spare handle for TJW-series jack wheels."])
    ws.append([])
    ws.append(list(CRH8_HEADER))
    for row in CRH8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Twin jack wheel TWJ3 — assembly instruction", level=1)
    doc.add_paragraph("Note: the wheels are greased for life; do not add grease at this station.")
    table = doc.add_table(rows=1, cols=len(TWJ3_HEADER))
    table.style = "Table Grid"
    for cell, text in zip(table.rows[0].cells, TWJ3_HEADER):
        cell.text = text
    for row in TWJ3_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind464"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "crh8-routing.xlsx")
    make_docx(DOCS / "twj3-assembly.docx")
