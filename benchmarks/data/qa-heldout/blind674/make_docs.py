"""Generate the Excel and Word documents of the blind674 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gcb2-routing.xlsx (openpyxl: a title line, then a step table with op codes 10-80,
times in seconds, a Predecessors column) and docs/tpr6-work-instruction.docx (python-docx: a
heading and a step table without predecessors, times in minutes).
The Markdown table (prl5) and the numbered text instruction (rcb9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GCB2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp carrier frame", "Clamp the die-cast carrier frame in the carrier fixture", "carrier fixture",
     "1 carrier frame p16586 (base)", 30, ""),
    (20, "Press guide bushings", "Press the two linear guide bushings into the frame bores", "arbor press",
     "2 guide bushings p16587", 55, "10"),
    (30, "Insert guide rods", "Slide the guide rods through the bushings and center them", "rod alignment gauge",
     "2 guide rods p16588", 40, "20"),
    (40, "Mount cutter blade", "Set the cutter blade on the carrier plate and fasten it with three M3 screws",
     "torque screwdriver", "1 cutter blade p16589; 3 M3 pan head screws p16590", 70, "10"),
    (50, "Set blade gap", "Shim the blade against the fixed counter blade and check the gap", "feeler gauge",
     "", 95, "40"),
    (60, "Fit return spring", "Hook the return spring between the carrier plate and the frame", "spring hook",
     "1 return spring p16591", 25, "30, 50"),
    (70, "Attach cam follower", "Screw the cam follower onto the carrier plate", "torque screwdriver",
     "1 cam follower p16592", 35, "60"),
    (80, "Cycle test", "Run the carrier through 50 cut strokes and check for binding", "cycle tester",
     "", 120, "70"),
]

TPR6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    ("1", "Load shaft", "Lay the linerless roller shaft in the V-block fixture", "V-block fixture",
     "1 linerless roller shaft p16598 (base)", "0.5"),
    ("2", "Prime core", "Brush silicone primer onto the shaft core", "primer dauber",
     "1 silicone primer p16585", "1.5"),
    ("3", "Fit non-stick sleeve", "Pull the plasma-coated non-stick sleeve over the primed core", "sleeve expander",
     "1 non-stick sleeve p16599", "2"),
    ("4", "Press bearings", "Press a flanged ball bearing onto each journal", "arbor press",
     "2 flanged ball bearings p16582", "1"),
    ("5", "Secure E-clips", "Snap an E-clip into the groove beside each bearing", "E-clip pliers",
     "2 E-clips p16584", "0.5"),
    ("6", "Measure diameter", "Measure the sleeve diameter at three points along the roller", "micrometer",
     "", "1"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Guillotine cutter blade carrier GCB2"
    for r, row in enumerate(GCB2_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: linerless platen roller TPR6", level=1)
    doc.add_paragraph("Steps are done in the order listed.")
    table = doc.add_table(rows=0, cols=len(TPR6_ROWS[0]))
    table.style = "Table Grid"
    for row in TPR6_ROWS:
        cells = table.add_row().cells
        for cell, value in zip(cells, row):
            cell.text = value
    doc.core_properties.author = "blind674"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "gcb2-routing.xlsx")
    make_docx(DOCS / "tpr6-work-instruction.docx")
