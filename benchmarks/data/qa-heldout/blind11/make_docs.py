"""Write the two office documents of the blind11 held-out set into docs/ (needs openpyxl and python-docx).

    ../../../../.venv/bin/python make_docs.py

docs/ifp4_routing.xlsx: an Excel routing sheet for the infusion pump IFP4 (Op codes 10-100, a merged
title row, times in minutes under a `Std. time (min)` header, `Preceding ops` naming Op codes).
docs/oxm5-work-instruction.docx: a Word work instruction for the pulse oximeter OXM5 (a heading, a note
and Word-numbered paragraphs `Operation: description. Tool: ... Part: ... Time: ... After: ...`).
The Markdown routing (LDR7) and the prose text (NBZ3) in docs/ are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

IFP4_ROWS = [
    (10, "Mount chassis", "Place the lower housing chassis in the assembly fixture, pump channel to the front",
     "assembly fixture", "1 lower housing p2901 (base)", 0.5, None),
    (20, "Install stepper motor", "Fix the peristaltic stepper motor to the chassis with four screws",
     "electric screwdriver", "1 stepper motor p2902; 4 M3 screws p2903", 1.5, "10"),
    (30, "Press pumping cam", "Press the pumping cam onto the motor shaft up to the shoulder",
     "arbor press", "1 pumping cam p2904", 0.75, "20"),
    (40, "Insert main board", "Place the main control board on the standoffs and plug the motor cable",
     "ESD tweezers", "1 main control board p2905; 4 standoffs p2906", 2, "10"),
    (50, "Mount air-in-line sensor", "Clip the ultrasonic air bubble sensor into the tubing channel",
     "ESD tweezers", "1 air-in-line sensor p2907", 1, "40"),
    (60, "Connect battery pack", "Plug the Li-ion battery pack into the board and fasten the strap",
     None, "1 battery pack p2908; 1 battery strap p2909", 0.5, "40"),
    (70, "Assemble pump door", "Hang the pump door on the hinge pins and press the pins home",
     "arbor press", "1 pump door p2910; 2 hinge pins p2911", 1.25, "30, 50"),
    (80, "Close housing", "Put the upper housing on and drive in the six screws",
     "electric screwdriver", "1 upper housing p2912; 6 M3 screws p2903", 1.5, "60, 70"),
    (90, "Flow accuracy test", "Run the test set at 100 ml/h and compare the delivered volume",
     "flow analyser", None, 3, "80"),
    (100, "Apply labels", "Stick the rating label and the UDI label on the rear housing",
     None, "1 rating label p2913", 0.5, "90"),
]


def workbook() -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Infusion pump IFP4 (rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in IFP4_ROWS:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 26
    ws.column_dimensions["C"].width = 70
    ws.column_dimensions["E"].width = 44
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Clean room class 8. Every unit gets a serial number before the flow test."
    wb.save(DOCS / "ifp4_routing.xlsx")


OXM5_PARAS = [
    "Prepare bottom shell: lay the bottom shell in the nest, battery bay up. Tool: assembly nest. "
    "Part: 1 bottom shell p2941 (base). Time: 15 s.",
    "Place sensor board: place the sensor board with the red LED and the photodiode onto the locating pins. "
    "Tool: ESD tweezers. Part: 1 sensor board p2942. Time: 40 s. After: 1.",
    "Mount display: clip the OLED display into the top shell and plug its flex cable. Tool: ESD tweezers. "
    "Part: 1 top shell p2943, 1 OLED display p2944. Time: 50 s. After: 1.",
    "Fit hinge spring: join the two shells with the hinge pin and hook the torsion spring. Tool: spring hook. "
    "Part: 1 torsion spring p2945, 1 hinge pin p2946. Time: 35 s. After: 2, 3.",
    "Install battery contacts: push the two battery contacts into the bay slots. Tool: contact insertion tool. "
    "Part: 2 battery contacts p2947. Time: 25 s. After: 1.",
    "Insert finger pads: press the silicone finger pads into both shells. "
    "Part: 2 silicone finger pads p2948. Time: 20 s. After: 4, 5.",
    "Function check: insert the batteries, switch on and check the reading on the simulator. Tool: SpO2 simulator. "
    "Part: 2 AAA batteries p2949. Time: 60 s. After: 6.",
]


def instruction() -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fingertip pulse oximeter OXM5", level=1)
    doc.add_paragraph("Note: ESD wrist strap and finger cots at this station.")
    for text in OXM5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind11"
    doc.save(str(DOCS / "oxm5-work-instruction.docx"))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook()
    instruction()
