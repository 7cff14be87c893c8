"""Generate the Word and Excel documents of the blind438 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/kph3-routing.xlsx (openpyxl: a title line above the step table, op codes 10-90, times in
seconds, a second sheet of revision notes without a step table) and docs/itu6-assembly.docx
(python-docx: heading, a note, numbered paragraphs with After references, no times).
The Markdown table (mdb5) and the numbered plain-text steps (kes8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KPH3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load front shell", "Lay the front housing shell face down in the keypad nest.", "keypad nest",
     "1 front housing shell p12650 (base)", 15, ""),
    (20, "Insert key mat", "Lay the silicone key mat into the shell and push every key through its hole.",
     "key mat roller", "1 silicone key mat p12651", 30, "10"),
    (30, "Fit light pipe", "Push the light pipe into the slot above the keys.", "ESD tweezers",
     "1 light pipe p12653", 20, "10"),
    (40, "Mount keypad PCB", "Place the keypad PCB on the bosses and drive in the three screws.", "torque driver",
     "1 keypad PCB p12652; 3 M3 screws p12645", 50, "20; 30"),
    (50, "Seat rear gasket", "Press the rear gasket into the groove around the shell.", "gasket roller",
     "1 rear gasket p12654", 35, "40"),
    (60, "Attach back plate", "Put the back plate on and snap the four clips home.", "snap press",
     "1 back plate p12655", 25, "50"),
    (70, "Apply rating label", "Print the rating label and stick it on the back plate.", "label printer",
     "1 rating label p12656", 10, "60"),
    (80, "Backlight test", "Power the PCB and check that all twelve keys light up.", "keypad tester", "", 60, "60"),
    (90, "Leak test", "Pressurise the housing to 20 kPa and watch the decay for one minute.", "leak tester", "",
     90, "70; 80"),
]

ITU6_PARAS = [
    "Load thumbturn housing: seat the thumbturn housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 thumbturn housing p12647 (base).",
    "Fit thumbturn knob: push the knob onto the housing hub until it clicks. Tool: knob press. "
    "Part: 1 thumbturn knob p12648. After: 1.",
    "Hook return spring: hook the return spring between the knob hub and the housing post. Tool: spring hook. "
    "Part: 1 return spring p12659. After: 2.",
    "Insert battery tray: slide the battery tray into the housing rails. Tool: assembly fixture. "
    "Part: 1 battery tray p12649. After: 1.",
    "Solder battery leads: solder the two battery leads to the tray contacts. Tool: soldering iron. After: 4.",
    "Check knob return: turn the knob a quarter turn, let go and check that it springs back. Tool: torque gauge. "
    "After: 3, 5.",
    "Pairing test: pair the unit with the test phone and lock and unlock once. Tool: pairing tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Keypad housing KPH3 — routing sheet"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Outdoor smart lock keypad, IP65. Rev C."
    for n, row in enumerate(KPH3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=n, column=c, value=value)
            if n == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Revisions")
    notes["A1"] = "Rev"
    notes["B1"] = "Change"
    notes["A2"] = "B"
    notes["B2"] = "Light pipe moved above the keys."
    notes["A3"] = "C"
    notes["B3"] = "Leak test pressure raised to 20 kPa."
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Interior thumbturn unit ITU6 — assembly instruction", level=1)
    doc.add_paragraph("Note: the battery leads are live once the tray is in; do not short them.")
    for text in ITU6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind438"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "kph3-routing.xlsx")
    make_docx(DOCS / "itu6-assembly.docx")
