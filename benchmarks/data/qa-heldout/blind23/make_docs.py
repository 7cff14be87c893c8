"""Write the office/PDF documents of the blind23 held-out set into docs/ (run from anywhere).

    ../../../../.venv/bin/python make_docs.py

Writes docs/dpr5_routing.xlsx (openpyxl: a title row, a header, ten step rows, times in minutes)
and docs/hgn3-work-instruction.pdf (fpdf2: a heading, a note and numbered work-instruction lines,
no table). The Markdown table (bsd7-routing.md) and the prose text (bjn6-assembly.txt) are
written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

DPR5_HEADER = ["Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"]
DPR5_ROWS = [
    (1, "Mount column", "Bolt the steel column upright onto the base casting", "torque wrench",
     "1 base casting p3721 (base); 1 column p3722 (assembly); 4 hex bolts M10 p3723", 2, None),
    (2, "Fit rack", "Slide the gear rack and the rack collar onto the column", "rack alignment gauge",
     "1 gear rack p3724; 1 rack collar p3725", 1, "1"),
    (3, "Install table", "Put the work table bracket on the rack and clamp it", "hex key",
     "1 work table p3726; 1 table clamp p3727", 0.5, "2"),
    (4, "Assemble quill", "Press the two spindle bearings into the quill and insert the spindle", "arbor press",
     "1 quill p3728; 2 ball bearings p3702; 1 spindle p3729", 3, None),
    (5, "Mount head", "Lift the head casting onto the top of the column and tighten the set screws", "hex key",
     "1 head casting p3730; 2 set screws p3731", 2.5, "1"),
    (6, "Insert quill", "Insert the quill assembly into the head and wind up the quill return spring", "spring winder",
     "1 quill return spring p3732", 2, "4, 5"),
    (7, "Fit feed handles", "Screw the three feed handles into the pinion hub", "rubber mallet",
     "3 feed handles p3733", 1, "6"),
    (8, "Install motor", "Mount the motor on its bracket behind the head and fit both step pulleys", "open-end wrench",
     "1 motor p3734; 2 step pulleys p3735", 4, "5"),
    (9, "Fit V-belt and guard", "Lay the V-belt over the step pulleys, tension it and close the belt guard",
     "open-end wrench", "1 V-belt p3736; 1 belt guard p3737", 2, "6, 8"),
    (10, "Final check", "Fit the drill chuck, measure spindle runout and check the switch", "dial indicator",
     "1 drill chuck p3738", 3, "3, 7, 9"),
]

HGN3_LINES = [
    "1. Wind heating element: thread the heating coil onto the mica carrier. Tool: coil winding mandrel. "
    "Part: 1 heating coil p3741, 1 mica carrier p3742. Time: 55 s.",
    "2. Insert element tube: slide the wound element into the stainless nozzle tube. Tool: insertion sleeve. "
    "Part: 1 nozzle tube p3743. Time: 25 s. After: 1.",
    "3. Mount fan motor: press the impeller onto the motor shaft and set the motor into the left shell half. "
    "Tool: hand press. Part: 1 fan motor p3744, 1 impeller p3745, 1 left shell half p3746. Time: 40 s.",
    "4. Wire thermal cut-out: solder the thermal cut-out and the element leads to the terminal block. "
    "Tool: soldering iron. Part: 1 thermal cut-out p3747. Time: 1.5 min. After: 2.",
    "5. Fit rocker switch: snap the two-stage rocker switch into the handle and connect the motor leads. "
    "Tool: crimping pliers. Part: 1 rocker switch p3748. Time: 35 s. After: 3.",
    "6. Connect power cord: clamp the power cord in the strain relief and wire it to the switch. "
    "Tool: crimping pliers. Part: 1 power cord p3749, 1 strain relief p3750. Time: 45 s. After: 5.",
    "7. Close shell: lay the element tube into its seat, put the right shell half on and drive in the screws. "
    "Tool: electric screwdriver. Part: 1 right shell half p3751, 5 self-tapping screws p3752. Time: 1 min. "
    "After: 4, 6.",
    "8. Temperature test: run the gun at both stages and measure the outlet air temperature. "
    "Tool: thermocouple probe. Time: 80 s. After: 7.",
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Assembly routing: drill press DPR5"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(DPR5_HEADER)
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in DPR5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: heat gun HGN3", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 10)
    doc.multi_cell(0, 6, "Note: the shell halves are handled with cotton gloves.", new_x="LMARGIN", new_y="NEXT")
    for line in HGN3_LINES:
        doc.multi_cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "dpr5_routing.xlsx")
    pdf(DOCS / "hgn3-work-instruction.pdf")
