"""Generate the Excel and Word documents of the blind643 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lgs8-routing.xlsx (openpyxl: a title row, a header row, op codes 10-80, times in seconds)
and docs/tph4-assembly.docx (python-docx: a heading and a step table with an After column, no times).
The Markdown table (fph2) and the prose text (sls7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LGS8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp outer tube", "Clamp the carbon outer tube in the strut fixture.", "strut fixture",
     "1 outer tube p16067 (base)", 25, ""),
    (20, "Insert damper spring", "Drop the damper spring into the outer tube.", "spring guide",
     "1 damper spring p16069", 45, "10"),
    (30, "Fill damping oil", "Fill 5 ml of damping oil on top of the spring.", "oil syringe", "", 30, "20"),
    (40, "Prepare piston rod", "Roll the guide seal onto the piston rod.", "seal cone",
     "1 guide seal p16068; 1 piston rod p16070", 35, "10"),
    (50, "Insert piston rod", "Push the sealed piston rod into the outer tube.", "arbor press", "", 60, "30; 40"),
    (60, "Fit clamp collar", "Put the clamp collar on the tube end and tighten its two screws.", "torque driver",
     "1 clamp collar p16072; 2 M3 cap screws p16066", 50, "50"),
    (70, "Fit foot pad", "Knock the rubber foot pad onto the rod end.", "rubber mallet",
     "1 rubber foot pad p16071", 20, "50"),
    (80, "Compression test", "Compress the strut on the load tester and record the spring rate.", "load tester",
     "", 90, "60; 70"),
]

TPH4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Mount hub plate", "Set the hub plate on the hub fixture pins.", "hub fixture",
     "1 hub plate p16073 (base)", ""),
    ("2", "Insert blades", "Slide the three blades into the blade slots.", "blade jig",
     "3 propeller blades p16074", "1"),
    ("3", "Press bearing", "Press the ball bearing into the centre bore.", "arbor press",
     "1 ball bearing p16075", "1"),
    ("4", "Fit clamp ring", "Place the clamp ring over the blade roots and tighten the six cap screws.",
     "torque driver", "1 clamp ring p16076; 6 M3 cap screws p16066", "2; 3"),
    ("5", "Seal screw heads", "Cover the screw heads with threadlocker.", "threadlocker dispenser",
     "1 threadlocker p16064", "4"),
    ("6", "Runout check", "Measure the blade tip runout with the dial gauge.", "dial gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: landing gear strut LGS8"])
    ws.append([])
    for row in LGS8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tri-blade propeller hub TPH4 — assembly instruction", level=1)
    table = doc.add_table(rows=0, cols=len(TPH4_ROWS[0]))
    table.style = "Table Grid"
    for row in TPH4_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind643"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lgs8-routing.xlsx")
    make_docx(DOCS / "tph4-assembly.docx")
