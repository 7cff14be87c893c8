"""Generate the Word and Excel documents of the blind507 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsa5-routing.docx (python-docx, heading, a note and a step table with op codes, times in seconds)
and docs/esa7-worksheet.xlsx (openpyxl, one sheet, title rows and a step table without predecessors,
times in minutes). The Markdown table (rbk3) and the numbered text (trb6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSA5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Load anchor plate", "Place the anchor plate in the anchor nest", "anchor nest",
     "1 anchor plate p13808 (base)", "15", ""),
    ("20", "Press centre bearing", "Press the centre bearing into the plate bore", "arbor press",
     "1 centre bearing p13809", "40", "10"),
    ("30", "Fit winding cone", "Slide the winding cone over the bearing and line up the set screw holes", "cone gauge",
     "1 winding cone p13810", "30", "20"),
    ("40", "Start lag screws", "Start the four lag screws in the mounting holes", "impact driver",
     "4 lag screws p13802", "50", "10"),
    ("50", "Tighten set screws", "Tighten both set screws of the winding cone", "torque wrench",
     "2 set screws p13811", "35", "30; 40"),
    ("60", "Apply warning label", "Stick the spring tension warning label on the plate face", "label applicator",
     "1 warning label p13812", "10", "50"),
    ("70", "Final inspection", "Check bearing seat and cone alignment with the go/no-go gauge", "go/no-go gauge",
     "", "45", "60"),
]

ESA7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    (1, "Load anchor angle", "Put the anchor angle in the anchor nest", "anchor nest",
     "1 anchor angle p13816 (base)", 0.5),
    (2, "Fit spring clip", "Snap the spring clip into the angle slot", "clip pliers", "1 spring clip p13817", 1),
    (3, "Drive lag screws", "Drive the two lag screws through the angle", "impact driver", "2 lag screws p13802", 1.5),
    (4, "Attach cable eye bolt", "Fit the safety cable eye bolt and torque it", "torque wrench",
     "1 cable eye bolt p13818", 2),
    (5, "Apply warning label", "Put the spring tension warning label on the angle", "label applicator",
     "1 warning label p13812", 0.5),
    (6, "Pull test", "Load the anchor on the pull tester to the rated force", "pull tester", "", 3),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Routing sheet: spring anchor plate TSA5", level=1)
    doc.add_paragraph("Note: torsion spring side, do not mix with extension spring parts.")
    table = doc.add_table(rows=0, cols=len(TSA5_ROWS[0]))
    table.style = "Table Grid"
    for row in TSA5_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind507"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "ESA7"
    ws.append(["Work sheet — extension spring anchor ESA7"])
    ws.append(["Revision: 2"])
    ws.append([])
    for row in ESA7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsa5-routing.docx")
    make_xlsx(DOCS / "esa7-worksheet.xlsx")
