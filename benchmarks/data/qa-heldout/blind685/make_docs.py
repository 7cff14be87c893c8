"""Generate the Excel and Word documents of the blind685 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/icm6-routing.xlsx (openpyxl: two title rows, op codes 10-70, a Preceding ops column,
times in seconds) and docs/rhg7-assembly.docx (python-docx: a heading and numbered work instruction
paragraphs, times in seconds and minutes, no predecessors: document order).
The Markdown table (rhd5) and the numbered plain text (ics3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ICM6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cage body", "Place the cage body in the cage fixture, outlet down.", "cage fixture",
     "1 cage body p16770 (base)", 15, ""),
    (20, "Press jewel bearing", "Press the jewel bearing into the cage floor.", "arbor press",
     "1 jewel bearing p16771", 35, "10"),
    (30, "Insert impeller", "Lower the multi-jet impeller onto the jewel bearing.", "impeller gripper",
     "1 multi-jet impeller p16772", 20, "20"),
    (40, "Clip flow vanes", "Clip the four flow straightener vanes into the inlet slots.", "vane inserter",
     "4 straightener vanes p16773", 50, "10"),
    (50, "Screw top plate", "Set the top plate over the impeller shaft and drive in the three screws.",
     "torque driver", "1 top plate p16774; 3 M3 self-tapping screws p16766", 40, "30; 40"),
    (60, "Fit regulating screw", "Turn the regulating screw into the bypass to its preset depth.",
     "adjusting key", "1 regulating screw p16775", 25, "50"),
    (70, "Spin check", "Blow air through the inlet and check that the impeller spins freely.", "spin tester",
     "", 30, "60"),
]

RHG7_PARAS = [
    "Load glycerine housing: place the housing in the register nest, window up. Tool: register nest. "
    "Part: 1 glycerine housing p16768 (base). Time: 15 s.",
    "Insert dial cartridge: push the sealed dial cartridge into the housing until it clicks. "
    "Tool: cartridge pusher. Part: 1 dial cartridge p16769. Time: 40 s.",
    "Fill damping liquid: fill the housing with glycerine up to the fill mark. Tool: dosing syringe. "
    "Time: 1.5 min.",
    "Fit lid gasket: roll the lid gasket into the groove of the housing rim. Tool: gasket roller. "
    "Part: 1 lid gasket p16765. Time: 20 s.",
    "Screw register lid: put on the register lid and drive in the four screws crosswise. Tool: torque driver. "
    "Part: 1 register lid p16767, 4 M3 self-tapping screws p16766. Time: 1 min.",
    "Leak test: pressurise the filled housing to 0.5 bar and check the pressure decay. Tool: leak tester. "
    "Time: 2 min.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: multi-jet impeller cage ICM6"])
    ws.append(["Line 3, revision C, released by process engineering"])
    for row in ICM6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Glycerine-filled register housing RHG7 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear nitrile gloves when handling glycerine.")
    for text in RHG7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind685"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "icm6-routing.xlsx")
    make_docx(DOCS / "rhg7-assembly.docx")
