"""Generate the Excel and Word documents of the blind103 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ptr6-routing.xlsx (openpyxl: a title row, a routing table with op codes 10-90, times in
minutes, no predecessor column, a Total row) and docs/fsu3-assembly.docx (python-docx: a heading,
a note, and a step table with a Predecessors column and no times).
The Markdown table (sth4) and the numbered plain text (scb9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PTR6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)"),
    (10, "Set tray base", "Place the tray base in the tray fixture, front edge towards you.", "tray fixture",
     "1 tray base p8941 (base)", 0.25),
    (20, "Snap in lift plate", "Snap the lift plate onto the hinge pins of the base.", "tray fixture",
     "1 lift plate p8942", 0.5),
    (30, "Fit lift springs", "Set the two lift springs into the pockets under the lift plate.", "spring hook",
     "2 compression springs p8943", 0.75),
    (40, "Install paper guides", "Slide the left and right paper guides into the rack track and engage the pinion.",
     "guide setting gauge", "2 side paper guides p8944; 1 pinion gear p8945", 1),
    (50, "Clip end stop", "Clip the rear end stop into the A4 slot of the base.", "guide setting gauge",
     "1 end stop p8946", 0.5),
    (60, "Stick separation pad", "Stick the cork separation pad onto the front of the lift plate and roll it down.",
     "pad roller", "1 separation pad p8947", 0.5),
    (70, "Screw front cover", "Fit the front cover and drive in the screws.", "electric screwdriver",
     "1 front cover p8948; 3 M3 screws p8910", 1.25),
    (80, "Apply size label", "Stick the paper size label into the recess of the front cover.", "label applicator",
     "1 size label p8949", 0.25),
    (90, "Slide-in check", "Push the tray into the test frame and read the paper size sensor.", "test frame",
     "", 1.5),
]

FSU3_ROWS = [
    ("No.", "Work step", "Details", "Equipment", "Components", "Predecessors"),
    ("1", "Load fuser frame", "Put the fuser frame into the fuser fixture.", "fuser fixture",
     "1 fuser frame p8961 (base)", ""),
    ("2", "Install heat roller", "Lower the heat roller with its two bushings into the upper frame slots.",
     "roller gripper", "1 heat roller p8962; 2 heat-resistant bushings p8963", "1"),
    ("3", "Insert halogen lamp", "Thread the halogen heater lamp through the heat roller.", "lamp holder",
     "1 halogen lamp p8964", "2"),
    ("4", "Install pressure roller", "Set the pressure roller into the lower frame slots.", "roller gripper",
     "1 pressure roller p8965", "1"),
    ("5", "Hook pressure springs", "Hook the two pressure springs onto the roller arms.", "spring hook",
     "2 pressure springs p8966", "4"),
    ("6", "Clip thermistor", "Clip the thermistor and the thermal fuse against the heat roller.", "ESD tweezers",
     "1 thermistor p8967; 1 thermal fuse p8968", "3"),
    ("7", "Press drive gear", "Grease the shaft end and press the drive gear onto the heat roller shaft.",
     "arbor press", "1 fuser drive gear p8969; 1 gear grease p8930", "3, 5"),
    ("8", "Screw fuser cover", "Fit the fuser cover and tighten both shoulder screws.", "electric screwdriver",
     "1 fuser cover p8970; 2 shoulder screws p8971", "6, 7"),
    ("9", "Resistance check", "Measure lamp and thermistor resistance at the connector.", "multimeter", "", "8"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PTR6"
    ws.append(["Routing sheet: printer paper tray PTR6"])
    ws.append([])
    for row in PTR6_ROWS:
        ws.append(list(row))
    ws.append(["Total", "", "", "", "", sum(r[5] for r in PTR6_ROWS[1:])])
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fuser unit FSU3 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the heat roller by its ends only; do not touch the coating.")
    table = doc.add_table(rows=0, cols=len(FSU3_ROWS[0]))
    table.style = "Table Grid"
    for row in FSU3_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind103"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ptr6-routing.xlsx")
    make_docx(DOCS / "fsu3-assembly.docx")
