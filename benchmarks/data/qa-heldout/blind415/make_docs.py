"""Generate the Word and Excel documents of the blind415 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/teh6-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/vad3-routing.xlsx (openpyxl, title row, blank row, step table with op codes, times in seconds).
The Markdown table (trh4) and the prose instruction (aad7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TEH6_PARAS = [
    "Mount base plate: place the base plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 base plate p12271 (base).",
    "Screw drive motor: screw the geared drive motor onto the base plate with the two motor screws. "
    "Tool: torque driver. Part: 1 geared motor p12272, 2 motor screws p12273. After: 1.",
    "Insert spindle: push the drive spindle into the gearbox output. Tool: pin pusher. "
    "Part: 1 drive spindle p12274. After: 2.",
    "Fit circuit board: plug the circuit board onto the motor connector and clip it to the base plate. "
    "Tool: ESD tweezers. Part: 1 circuit board p12275. After: 1.",
    "Attach union nut: screw the union nut onto the thread of the base plate. Tool: hook wrench. "
    "Part: 1 union nut M30x1.5 p12265. After: 3.",
    "Insert batteries: place the two AA batteries in the battery compartment, observing polarity. "
    "Tool: battery gauge. Part: 2 AA batteries p12276. After: 4.",
    "Snap front cover: snap the front cover with the display window onto the base plate. Tool: snap press. "
    "Part: 1 front cover p12277. After: 5, 6.",
    "Display test: switch on, check every display segment and let the motor run one full stroke. "
    "Tool: function tester. After: 7.",
]

VAD3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp adapter body", "Clamp the brass adapter body in the collet fixture.", "collet fixture",
     "1 adapter body p12267 (base)", 15, ""),
    (20, "Fit O-ring", "Roll the O-ring into the inner groove of the adapter body.", "O-ring tool",
     "1 O-ring p12266", 20, "10"),
    (30, "Press clamping sleeve", "Press the slotted clamping sleeve into the adapter bore.", "sleeve press",
     "1 clamping sleeve p12268", 30, "20"),
    (40, "Drive grub screws", "Drive the three grub screws into the adapter collar.", "torque driver",
     "3 grub screws p12269", 45, "10"),
    (50, "Insert extension pin", "Insert the extension pin that carries the stroke on to the valve.", "pin pusher",
     "1 extension pin p12270", 25, "30; 40"),
    (60, "Laser mark", "Laser-mark the valve type code on the collar.", "laser marker", "", 35, "50"),
    (70, "Leak test", "Pressurise the adapter to 1 bar and check for leaks.", "leak test bench", "", 60, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Programmable radiator thermostat TEH6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap while the circuit board is handled.")
    for text in TEH6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind415"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: radiator valve adapter VAD3"])
    ws.append([])
    for row in VAD3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "teh6-assembly.docx")
    make_xlsx(DOCS / "vad3-routing.xlsx")
