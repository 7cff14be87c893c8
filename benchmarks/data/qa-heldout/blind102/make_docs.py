"""Generate the Word and Excel documents of the blind102 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/sdh5-assembly.docx (python-docx: heading, a note, numbered Word-list paragraphs with
Tool / Part / After fields, no times) and docs/kdb7-routing.xlsx (openpyxl: merged title row, one
step table with op codes 10-90 and times in minutes, plus a Notes sheet without steps).
The Markdown table (dlc4-routing.md) and the numbered plain text (mtl3-assembly.txt) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SDH5_PARAS = [
    "Clamp frame leaf: clamp the frame leaf of the hinge in the hinge fixture, knuckle up. "
    "Tool: hinge fixture. Part: 1 frame leaf p8840 (base).",
    "Press bronze bushing: press the bronze bushing into the knuckle of the frame leaf. "
    "Tool: arbor press. Part: 1 bronze bushing p8841. After: 1.",
    "Seat thrust bearing: lay the thrust bearing on the bushing collar, cage side down. "
    "Tool: bearing tweezers. Part: 1 thrust bearing p8842. After: 2.",
    "Press security pins: press the two hardened steel pins into the back edge of the door leaf as dog bolts. "
    "Tool: arbor press. Part: 1 door leaf p8843, 2 hardened steel pins p8806. After: 1.",
    "Join the leaves: set the door leaf knuckle over the frame knuckle and drive the hinge pin through both. "
    "Tool: pin punch. Part: 1 hinge pin p8844. After: 3, 4.",
    "Fit grease nipple: screw the grease nipple into the head of the hinge pin. "
    "Tool: torque driver. Part: 1 grease nipple p8845. After: 5.",
    "Secure pin cap: put the pin cap on the lower end of the pin and drive in the two screws. "
    "Tool: torque driver. Part: 1 pin cap p8846, 2 M4 screws p8847. After: 5.",
    "Swing check: swing the door leaf through its full opening and measure the axial play. "
    "Tool: feeler gauge. After: 6, 7.",
]

KDB7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops")
KDB7_ROWS = [
    (10, "Load bolt housing", "Place the bolt housing in the assembly nest, bolt opening towards the operator",
     "assembly nest", "1 bolt housing p8820 (base)", 0.25, None),
    (20, "Insert deadbolt", "Slide the deadbolt into the housing guide until it stops", "assembly nest",
     "1 deadbolt p8821", 0.5, "10"),
    (30, "Hook return spring", "Hook the return spring between the deadbolt and the housing post", "spring hook",
     "1 return spring p8822", 0.5, "20"),
    (40, "Mount geared motor", "Set the geared motor on its bracket and drive in the two screws", "torque driver",
     "1 geared motor p8823; 2 M3 screws p8824", 1.5, "10"),
    (50, "Press drive cam", "Press the drive cam onto the motor shaft so that it engages the bolt rack",
     "arbor press", "1 drive cam p8825", 0.75, "30; 40"),
    (60, "Mount keypad board", "Place the keypad board in the front cover and fix it with four screws",
     "torque driver", "1 front cover p8829; 1 keypad board p8826; 4 M3 screws p8824", 2, "50"),
    (70, "Connect harness", "Plug the wiring harness into the keypad board and the motor", "connector pliers",
     "1 wiring harness p8827", 1, "60"),
    (80, "Insert batteries", "Put the AA cells into the battery holder, observing polarity", "polarity checker",
     "4 AA cells p8828", 0.5, "70"),
    (90, "Function test", "Enter the master code and check that the bolt throws and retracts fully", "lock tester",
     None, 2, "80"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Safe door hinge SDH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease every bearing surface before it is assembled.")
    for text in SDH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind102"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: keypad deadbolt KDB7"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(KDB7_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in KDB7_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 52, 15, 14)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Revision C, line 4. Battery cells are supplied by the customer kit."
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sdh5-assembly.docx")
    make_xlsx(DOCS / "kdb7-routing.xlsx")
