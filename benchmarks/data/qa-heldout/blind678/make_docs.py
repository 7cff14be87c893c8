"""Generate the Word and Excel documents of the blind678 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dkh3-assembly.docx (python-docx: a heading, a note, numbered paragraphs, no times,
no predecessors: document order) and docs/tsb7-routing.xlsx (openpyxl: a title row, a routing
table with op codes 10-90, times in seconds, predecessors by op code).
The Markdown table (plh5) and the prose text (csb9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DKH3_PARAS = [
    "Fix hinge bracket: clamp the hinge bracket in the hinge fixture. Tool: hinge fixture. "
    "Part: 1 hinge bracket p16647 (base).",
    "Insert damper: push the damper cylinder into the bracket sleeve until it bottoms. Tool: damper press. "
    "Part: 1 damper cylinder p16648.",
    "Grease damper rod: coat the exposed damper rod with a thin film of hinge grease. Tool: grease dispenser. "
    "Part: 1 hinge grease p16644.",
    "Attach lid plate: lay the lid plate on the bracket so that the pivot holes line up. Tool: hinge fixture. "
    "Part: 1 lid plate p16649.",
    "Press hinge pin: press the hinge pin through the bracket and the lid plate. Tool: pin press. "
    "Part: 1 hinge pin p16643.",
    "Hook damper rod: hook the end of the damper rod onto the lug of the lid plate. Tool: needle-nose pliers.",
    "Damping test: let the lid plate fall from fully open and check that it closes slowly without stopping. "
    "Tool: stopwatch.",
]

TSB7_TITLE = "Routing sheet: thermostat switch bracket TSB7"
TSB7_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Time (s)", "Predecessors"),
    (10, "Load bracket", "Clamp the switch bracket in the bracket nest", "bracket nest",
     "1 switch bracket p16650 (base)", 12, ""),
    (20, "Fit insulating washers", "Lay the two insulating washers over the mounting holes", "tweezers",
     "2 insulating washers p16654", 18, "10"),
    (30, "Rivet terminal tabs", "Rivet the three terminal tabs to the bracket tongue", "rivet press",
     "3 terminal tabs p16653", 35, "10"),
    (40, "Seat thermostat disc", "Set the bimetal disc into the bracket cup, dished side down", "disc placement tool",
     "1 bimetal thermostat disc p16651", 22, "20"),
    (50, "Mount snap switch", "Place the snap-action switch over the disc and fasten it with two screws",
     "torque screwdriver", "1 snap-action switch p16652; 2 M3 screws p16646", 48, "30, 40"),
    (60, "Solder tab leads", "Solder the switch leads to the terminal tabs", "soldering station", "", 55, "50"),
    (70, "Adjust switch gap", "Set the gap between the switch plunger and the disc", "feeler gauge", "", 40, "50"),
    (80, "Continuity test", "Check continuity across the terminal tabs with the disc cold", "continuity tester",
     "", 30, "60, 70"),
    (90, "Mark date code", "Laser-mark the date code onto the bracket", "laser marker", "", 15, "80"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Damped kettle hinge DKH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: the damper cylinder must not be pressed in at an angle.")
    for text in DKH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind678"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append([TSB7_TITLE])
    ws.append([])
    for row in TSB7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 22, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dkh3-assembly.docx")
    make_xlsx(DOCS / "tsb7-routing.xlsx")
