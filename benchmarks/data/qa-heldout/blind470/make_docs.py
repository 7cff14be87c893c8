"""Generate the Excel and Word documents of the blind470 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hac7-routing.xlsx (openpyxl: a title row, a blank row, a step table with op codes 10-90,
times in seconds, predecessors as op codes, and a Total row) and docs/cbx4-assembly.docx (python-docx:
a heading, a note paragraph and numbered paragraphs with Tool / Part / After fields, no times).
The Markdown table (srh3) and the numbered plain text (frl2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HAC7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load housing", "Place the actuator housing in the assembly nest.", "assembly nest",
     "1 actuator housing p13188 (base)", 15, ""),
    (20, "Press spindle bearing", "Press the spindle bearing into the housing seat.", "arbor press",
     "1 spindle bearing p13189", 35, "10"),
    (30, "Insert lead screw", "Thread the lead screw through the spindle bearing.", "spindle guide",
     "1 lead screw p13190", 40, "20"),
    (40, "Mount drive motor", "Bolt the DC motor to the gearbox flange.", "torque driver",
     "1 DC motor p13191; 4 M5 screws p13186", 60, "10"),
    (50, "Engage worm gear", "Slide the worm gear onto the lead screw and mesh it with the motor worm.", "arbor press",
     "1 worm gear p13192", 45, "30; 40"),
    (60, "Fit limit switches", "Clip the two limit switches onto the switch rail.", "ESD tweezers",
     "2 limit switches p13193", 30, "50"),
    (70, "Connect motor cable", "Crimp the connector on the motor cable and plug it into the motor.", "crimping tool",
     "1 motor cable p13194", 50, "60"),
    (80, "Close cover", "Put the housing cover on and drive in the cover screws.", "torque driver",
     "1 housing cover p13195; 4 M5 screws p13186", 55, "70"),
    (90, "Load test", "Drive the actuator to both end stops under 6000 N and record the motor current.",
     "load test bench", "", 90, "80"),
]

CBX4_PARAS = [
    "Mount box base: place the control box base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 box base p13196 (base).",
    "Fit control board: set the control board on the standoffs and screw it down. Tool: torque driver. "
    "Part: 1 control board p13197, 4 M5 screws p13186. After: 1.",
    "Apply sealing bead: run a bead of sealant along the groove of the base. Tool: sealant dispenser. After: 1.",
    "Crimp motor cable: crimp the connector on the motor cable and plug it into the board socket. "
    "Tool: crimping tool. Part: 1 motor cable p13194. After: 2.",
    "Set address switches: set the DIP switches on the control board to the bed type. Tool: ESD tweezers. "
    "After: 2.",
    "Close lid: set the lid on the sealed base and tighten the lid screws. Tool: torque driver. "
    "Part: 1 box lid p13198, 4 M5 screws p13186. After: 3, 4, 5.",
    "Function test: run the box with a test actuator through up, down and emergency lowering. "
    "Tool: function tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "HAC7"
    ws.append(["Bed height actuator HAC7 — assembly routing"])
    ws.append([])
    for row in HAC7_ROWS:
        ws.append(list(row))
    ws.append(["Total", "", "", "", "", sum(r[5] for r in HAC7_ROWS[1:]), ""])
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Actuator control box CBX4 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the control board at the ESD workstation only.")
    for text in CBX4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind470"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hac7-routing.xlsx")
    make_docx(DOCS / "cbx4-assembly.docx")
