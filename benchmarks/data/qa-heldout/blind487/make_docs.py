"""Generate the Word and Excel documents of the blind487 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbp15-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/ptb48-routing.xlsx (openpyxl, title lines and a step table with op codes 10-90, times in seconds).
The Markdown table (hst62) and the prose text (hhs27) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBP15_PARAS = [
    "Place battery box: set the rear battery box in the assembly fixture, open side up. Tool: assembly fixture. "
    "Part: 1 battery box p13475 (base).",
    "Insert cells: push both lithium-ion cells into the box, flat end against the spring. Tool: cell insertion jig. "
    "Part: 2 lithium-ion cells p13467. After: 1.",
    "Solder charge socket: solder the USB-C charge socket to the contact board at the box end. Tool: soldering iron. "
    "Part: 1 USB-C charge socket p13476. After: 1.",
    "Connect lamp lead: solder the lamp lead to the contact board and route it out through the cable notch. "
    "Tool: soldering iron. Part: 1 lamp lead p13477. After: 2, 3.",
    "Close lid: fit the box lid and drive in the two screws. Tool: torque driver. "
    "Part: 1 box lid p13478, 2 self-tapping screws p13473. After: 4.",
    "Clip lead to strap: fasten the lamp lead along the strap with the two cable clips. Tool: clip pliers. "
    "Part: 2 cable clips p13465. After: 5.",
    "Charge test: connect the charger and check that the charge indicator lights and the cell voltage rises. "
    "Tool: battery tester. After: 6.",
]

PTB48_TITLE = [
    "Work instruction: power tool battery pack PTB48",
    "Note: 18 V, 5 cells in series. Wear insulated gloves when handling cells.",
]

PTB48_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Load lower cell holder", "Place the lower cell holder in the assembly nest.", "assembly nest",
     "1 lower cell holder p13466 (base)", 15, ""),
    (20, "Insert cells", "Insert the five cells into the holder with alternating polarity.", "cell insertion jig",
     "5 lithium-ion cells p13467", 50, "10"),
    (30, "Press upper cell holder", "Press the upper cell holder down over the cell tops.", "arbor press",
     "1 upper cell holder p13468", 20, "20"),
    (40, "Weld nickel strips", "Spot-weld the nickel strips across the cell terminals.", "spot welder",
     "4 nickel strips p13469", 90, "30"),
    (50, "Snap contact block", "Snap the terminal contact block into the housing shell.", "snap fixture",
     "1 housing shell p13472; 1 contact block p13470", 30, "10"),
    (60, "Solder BMS board", "Solder the battery management board to the nickel strips and the contact block.",
     "soldering iron", "1 BMS board p13471", 75, "40; 50"),
    (70, "Close housing", "Set the housing shell over the cell stack and drive in the four screws.", "torque driver",
     "4 self-tapping screws p13473", 40, "60"),
    (80, "Apply rating label", "Stick the rating label on the side of the housing.", "label applicator",
     "1 rating label p13474", 10, "70"),
    (90, "Charge-discharge test", "Run one charge and discharge cycle and log the capacity.", "battery tester",
     "", 180, "80"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Headlamp battery pack HBP15 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the cell polarity marks before each step.")
    for text in HBP15_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind487"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PTB48 routing"
    for r, line in enumerate(PTB48_TITLE, start=1):
        ws.cell(row=r, column=1, value=line)
    start = len(PTB48_TITLE) + 2
    for i, row in enumerate(PTB48_ROWS):
        for j, value in enumerate(row, start=1):
            ws.cell(row=start + i, column=j, value=value if value != "" else None)
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 40, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind487"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hbp15-assembly.docx")
    make_xlsx(DOCS / "ptb48-routing.xlsx")
