"""Generate the Excel and Word documents of the blind605 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tim8-routing.xlsx (openpyxl, a title row and a routing table with op codes 10-90,
times as text in seconds and minutes, a Predecessors column) and docs/skh6-assembly.docx
(python-docx, heading, a note and Word-numbered paragraphs with Tool/Part/After fields, no times).
The Markdown table (idg4) and the prose text (msk3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TIM8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time", "Predecessors"),
    (10, "Mount motor housing", "Clamp the motor housing in the motor fixture, flange down", "motor fixture",
     "1 motor housing p15422 (base)", "30 s", None),
    (20, "Press rotor bearing", "Press the ball bearing onto the commutator end of the rotor shaft", "bearing press",
     "1 rotor p15423; 1 ball bearing p15424", "45 s", "10"),
    (30, "Insert rotor", "Slide the rotor into the stator bore of the housing", "rotor guide",
     None, "1 min", "20"),
    (40, "Fit carbon brushes", "Set both carbon brushes into the brush holder and hook the brush springs",
     "brush tweezers", "2 carbon brushes p15425", "50 s", "10"),
    (50, "Mount end cap", "Put the end cap over the rotor and drive in the four screws", "torque driver",
     "1 end cap p15426; 4 M4 screws p15420", "1.5 min", "30; 40"),
    (60, "Press worm gear", "Press the worm gear onto the output shaft", "bearing press",
     "1 worm gear p15427", "40 s", "50"),
    (70, "Fit limit switch", "Clip the lower limit switch onto the end cap bracket", "ESD tweezers",
     "1 limit switch p15428", "35 s", "50"),
    (80, "Crimp motor leads", "Crimp the motor leads and the limit switch lead into the plug", "crimp pliers",
     None, "2 min", "60; 70"),
    (90, "Run test", "Run the motor through its full incline stroke and record the current", "motor test stand",
     None, "3 min", "80"),
]

SKH6_PARAS = [
    "Mount holder base: clamp the holder base in the key fixture. Tool: key fixture. "
    "Part: 1 holder base p15433 (base).",
    "Insert reed switch: push the reed switch into the pocket under the key seat. Tool: ESD tweezers. "
    "Part: 1 reed switch p15434. After: 1.",
    "Bond holding magnet: glue the disc magnet into the recess beside the key seat. Tool: adhesive dispenser. "
    "Part: 1 disc magnet p15421. After: 1.",
    "Solder switch leads: solder both reed switch leads to the terminal pins. Tool: soldering iron. After: 2.",
    "Fit return spring: set the return spring on the spring post behind the magnet. Tool: spring hook. "
    "Part: 1 return spring p15435. After: 3.",
    "Close key seat cover: put the key seat cover on and drive in the two screws. Tool: torque driver. "
    "Part: 1 key seat cover p15436, 2 M4 screws p15420. After: 4, 5.",
    "Continuity test: place a magnetic key on the seat and check that the reed switch closes. "
    "Tool: continuity tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: treadmill incline motor TIM8"])
    ws.append([])
    for row in TIM8_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind605"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Safety key holder SKH6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep magnets away from the reed switch tray until step 3.")
    for text in SKH6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind605"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tim8-routing.xlsx")
    make_docx(DOCS / "skh6-assembly.docx")
