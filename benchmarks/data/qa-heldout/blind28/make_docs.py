"""Write the two binary documents of the blind28 held-out set into docs/ (run from anywhere).

    ../../../../.venv/bin/python make_docs.py      # needs openpyxl and fpdf2

docs/dac7_routing.xlsx  door actuator DAC7: a workbook, a merged title row, one step table
                        (Step, Operation, Description, Tool, Parts, Duration, Predecessors),
                        durations written as "30 s", "1 min", "1.5 min", "0:40" and "3 min".
docs/phd2-work-instruction.pdf  pantograph head PHD2: a text PDF, a heading, a note line and a
                        numbered work instruction (N. Operation: ... Tool: ... Part: ... Time: ...
                        After: ...), times in minutes.
The Markdown routing (BCY4) and the prose instruction (SLA5) in docs/ are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

DAC7_ROWS = [
    (1, "Mount gearbox housing", "Set the gearbox housing in the actuator fixture, motor flange up",
     "actuator fixture", "1 gearbox housing p4021 (base)", "30 s", None),
    (2, "Press motor bearing", "Press the ball bearing into the housing seat until it bottoms",
     "arbor press", "1 ball bearing p4022", "45 s", "1"),
    (3, "Install drive motor", "Offer the DC drive motor to the flange and drive in the four screws",
     "electric screwdriver", "1 drive motor p4023; 4 M5 screws p4024", "1.5 min", "2"),
    (4, "Fit spindle nut", "Run the spindle nut onto the lead screw by hand to the end stop",
     None, "1 lead screw p4026; 1 spindle nut p4025", "1 min", "1"),
    (5, "Insert spindle assembly", "Insert the lead screw with its nut and the thrust washer into the housing",
     "arbor press", "1 thrust washer p4027", "50 s", "3, 4"),
    (6, "Mount limit switches", "Screw the open and closed limit switches to the switch rail",
     "electric screwdriver", "2 limit switches p4028", "0:40", "5"),
    (7, "Connect wiring harness", "Route the harness, crimp the motor leads and plug the switch connectors",
     "crimping pliers", "1 wiring harness p4029", "2 min", "6"),
    (8, "Attach mounting bracket", "Bolt the door mounting bracket to the housing lugs",
     "torque wrench", "1 mounting bracket p4030; 4 M10 hex bolts p4010", "1 min", "5"),
    (9, "Fit cover", "Lay the gasket in the groove, place the cover and drive in the cover screws",
     "electric screwdriver", "1 actuator cover p4031; 1 cover gasket p4032", "45 s", "7, 8"),
    (10, "Function test", "Run ten open/close cycles on the test bench and record the end-stop currents",
     "door test bench", None, "3 min", "9"),
]

PHD2_STEPS = [
    "1. Set strip carrier: place the aluminium strip carrier in the jig. Tool: head assembly jig. "
    "Part: 1 strip carrier p4041 (base). Time: 0.5 min.",
    "2. Bond carbon strip: bond the carbon contact strip into the carrier channel. Tool: adhesive dispenser. "
    "Part: 1 carbon strip p4042. Time: 4 min. After: 1.",
    "3. Fit end horns: bolt the two end horns to the carrier ends. Tool: socket wrench. "
    "Part: 2 end horns p4043, 4 M8 hex bolts p4044. Time: 2 min. After: 1.",
    "4. Mount spring boxes: mount the two suspension spring boxes under the carrier. Tool: socket wrench. "
    "Part: 2 spring boxes p4045. Time: 3 min. After: 2, 3.",
    "5. Install shunt cables: connect the shunt cables from the carrier to the frame lugs. Tool: socket wrench. "
    "Part: 2 shunt cables p4046. Time: 1.5 min. After: 4.",
    "6. Fit sensing tube: cut the air sensing tube to length and push it into the fittings. Tool: tube cutter. "
    "Part: 1 sensing tube p4047, 2 push-in fittings p4048. Time: 2.5 min. After: 2.",
    "7. Check strip height: measure the strip height at both ends and at the middle. Tool: height gauge. "
    "Time: 1 min. After: 5, 6.",
    "8. Final inspection: check the finish and stick on the identification label. "
    "Part: 1 identification label p4049. Time: 0.5 min. After: 7.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Door actuator DAC7, rev. A"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Step", "Operation", "Description", "Tool", "Parts", "Duration", "Predecessors"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in DAC7_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 26, 72, 22, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(path)


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(orientation="L", format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: pantograph head PHD2", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 9)
    doc.cell(0, 6, "Note: wear safety glasses while the adhesive is dispensed.", new_x="LMARGIN", new_y="NEXT")
    doc.ln(2)
    for line in PHD2_STEPS:
        doc.multi_cell(0, 5, line, new_x="LMARGIN", new_y="NEXT")
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "dac7_routing.xlsx")
    pdf(DOCS / "phd2-work-instruction.pdf")
