"""Generate the Excel workbook of the blind75 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/maj4-routing.xlsx (openpyxl, a title row and a step table with op codes 10-80,
times in seconds, a Preceding ops column) and docs/st5-assembly.docx (python-docx, a heading,
a note line and a step table with times in minutes and a Predecessors column). The Markdown
table (gl8) and the numbered plain text (dcg6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MAJ4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount joint housing", "Place the joint housing in the assembly fixture", "assembly fixture",
     "1 joint housing p7020 (base)", 15, ""),
    (20, "Press friction bushing", "Press the friction bushing into the housing bore", "seal press",
     "1 friction bushing p7021", 35, "10"),
    (30, "Insert pivot shaft", "Push the pivot shaft through the friction bushing", "arbor press",
     "1 pivot shaft p7022", 40, "20"),
    (40, "Stack disc springs", "Stack the four disc springs on the spring seat, alternating", "spring stacking jig",
     "4 disc springs p7023", 50, "10"),
    (50, "Fit tension nut", "Screw the tension nut onto the pivot shaft and set the preload", "torque driver",
     "1 tension nut p7024", 60, "30, 40"),
    (60, "Attach arm link", "Fix the arm link to the joint housing with two screws", "torque driver",
     "1 arm link p7025; 2 M5 screws p7026", 45, "50"),
    (70, "Snap on cover cap", "Press the cover cap onto the joint until it clicks", "assembly fixture",
     "1 cover cap p7027", 10, "60"),
    (80, "Check swivel torque", "Swivel the arm and measure the breakaway torque", "torque gauge", "", 30, "70"),
]

ST5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"),
    ("1", "Clamp base plate", "Clamp the tilt base plate in the tilt fixture", "tilt fixture",
     "1 base plate p7060 (base)", "0.5", ""),
    ("2", "Insert torsion spring", "Wind up the torsion spring and insert it into the spring housing",
     "spring compressor", "1 torsion spring p7061; 1 spring housing p7062", "1.5", "1"),
    ("3", "Mount tension knob", "Thread the tension knob onto the spring bolt", "knob wrench",
     "1 tension knob p7063; 1 spring bolt p7064", "1", "2"),
    ("4", "Fit lock lever", "Insert the tilt lock lever and rivet its detent plate", "rivet tool",
     "1 lock lever p7065; 1 detent plate p7066", "0.75", "1"),
    ("5", "Grease pivot", "Grease the two pivot bushings and set them into the base plate", "grease gun",
     "2 pivot bushings p7067; 1 gear grease p7046", "0.5", "1"),
    ("6", "Attach seat plate", "Bolt the seat plate onto the mechanism with four screws", "torque driver",
     "1 seat plate p7068; 4 M5 screws p7026", "2", "3; 4; 5"),
    ("7", "Tilt test", "Load the seat plate and check the tilt angle and every lock position", "tilt test rig",
     "", "1", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Synchro tilt mechanism ST5 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the spring compressor lock before each cycle.")
    table = doc.add_table(rows=0, cols=len(ST5_ROWS[0]))
    table.style = "Table Grid"
    for row in ST5_ROWS:
        cells = table.add_row().cells
        for c, text in zip(cells, row):
            c.text = text
    doc.core_properties.author = "blind75"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "MAJ4"
    ws.append(["Routing sheet: monitor arm joint MAJ4"])
    ws.append([])
    for row in MAJ4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "maj4-routing.xlsx")
    make_docx(DOCS / "st5-assembly.docx")
