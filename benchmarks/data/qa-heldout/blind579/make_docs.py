"""Generate the Word and Excel documents of the blind579 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/sav8-assembly.docx (python-docx: heading, a note paragraph, a step table without
times) and docs/sga2-routing.xlsx (openpyxl: title and revision lines above a step table,
times in minutes, a Total row). The Markdown table (kan3) and the numbered text (fsg5) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SAV8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Seat anvil block", "Place the hardened anvil block in the press nest, groove side up.",
     "press nest", "1 anvil block p15007 (base)", ""),
    ("2", "Press locating pins", "Press the two locating pins into the holes of the anvil block.",
     "arbor press", "2 locating pins p15008", "1"),
    ("3", "Fit clinch insert", "Set the clinch insert into the pocket of the anvil block.",
     "insert tweezers", "1 clinch insert p15009", "1"),
    ("4", "Rivet clinch insert", "Set the tubular rivet through the insert and close it.",
     "orbital riveter", "1 tubular rivet p15016", "3"),
    ("5", "Lay wear plate", "Lay the wear plate over the locating pins.",
     "press nest", "1 wear plate p15017", "2; 4"),
    ("6", "Screw wear plate", "Drive the two screws through the wear plate into the block.",
     "torque screwdriver", "2 M3 screws p15006", "5"),
    ("7", "Gauge clinch groove", "Check the depth of the clinch groove with the go/no-go gauge.",
     "groove gauge", "", "6"),
]

SGA2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Clamp guide channel", "Clamp the guide channel in the channel fixture", "channel fixture",
     "1 guide channel p15018 (base)", 0.5, None),
    (2, "Insert guide rod", "Push the long guide rod through the end tabs of the channel", "hand press",
     "1 long guide rod p15019", 0.75, "1"),
    (3, "Slide pusher spring", "Slide the pusher spring over the guide rod", "spring tweezers",
     "1 pusher spring p15011", 0.5, "2"),
    (4, "Fit staple follower", "Snap the staple follower into the channel track", "follower snap tool",
     "1 staple follower p15014", 1, "1"),
    (5, "Hook spring to follower", "Hook the front end of the spring onto the follower tab", "spring hook",
     None, 0.5, "3; 4"),
    (6, "Clip end stops", "Clip an end stop clip onto each end of the guide rod", "circlip pliers",
     "2 end stop clips p15013", 1, "5"),
    (7, "Crimp channel tabs", "Crimp the end tabs of the channel closed", "crimping pliers", None, 0.75, "6"),
    (8, "Pull force test", "Pull the follower back to full stroke and read the return force", "spring scale",
     None, 2, "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Heavy-duty stapler anvil SAV8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the hardened block.")
    table = doc.add_table(rows=0, cols=len(SAV8_ROWS[0]))
    table.style = "Table Grid"
    for row in SAV8_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind579"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SGA2"
    ws["A1"] = "Long-reach spring guide SGA2 — routing"
    ws["A2"] = "Revision: A"
    for r, row in enumerate(SGA2_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    total_row = 4 + len(SGA2_ROWS)
    ws.cell(row=total_row, column=1, value="Total")
    ws.cell(row=total_row, column=6, value=sum(row[5] for row in SGA2_ROWS[1:]))
    for col, width in zip("ABCDEFG", (6, 24, 58, 20, 30, 11, 8)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind579"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sav8-assembly.docx")
    make_xlsx(DOCS / "sga2-routing.xlsx")
