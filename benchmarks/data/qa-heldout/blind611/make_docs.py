"""Generate the Excel and Word documents of the blind611 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hhs6-routing.xlsx (openpyxl: title row, note row, blank row, step table with op codes
10-80, `Time (s)` and `Preceding ops`) and docs/uhs3-assembly.docx (python-docx: heading, a note
paragraph, numbered List Number paragraphs with Tool: / Part: / After:, no times).
The Markdown table (blm4) and the prose text (tld5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HHS6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load sensor housing", "Place the sensor housing in the nest, cable exit to the left.", "housing nest",
     "1 sensor housing p15528 (base)", 15, ""),
    (20, "Place hall board", "Set the hall sensor board onto the housing posts.", "ESD tweezers",
     "1 hall sensor board p15523", 25, "10"),
    (30, "Insert target magnet", "Push the target magnet into the magnet carrier pocket.", "magnet inserter",
     "1 target magnet p15529", 20, "10"),
    (40, "Solder sensor cable", "Solder the sensor cable wires to the board pads.", "soldering station",
     "1 sensor cable p15530", 60, "20"),
    (50, "Fit magnet carrier", "Snap the magnet carrier into the slide slot of the housing.", "snap fixture",
     "1 magnet carrier p15531", 30, "30; 40"),
    (60, "Pot electronics", "Fill the board cavity with potting compound up to the mark.", "potting dispenser",
     "1 potting compound p15532", 45, "50"),
    (70, "Close cover", "Put the sensor cover on and drive in the two screws.", "torque screwdriver",
     "1 sensor cover p15533; 2 M3 screws p15524", 35, "60"),
    (80, "Calibrate output", "Move the carrier along the travel gauge and teach the zero point.", "calibration gauge",
     "", 90, "70"),
]

UHS3_PARAS = [
    "Mount transducer: seat the ultrasonic transducer in the front housing. Tool: assembly fixture. "
    "Part: 1 front housing p15534 (base), 1 ultrasonic transducer p15535.",
    "Fit damping ring: roll the foam damping ring over the transducer rim. Tool: ring mandrel. "
    "Part: 1 damping ring p15536. After: 1.",
    "Place driver board: lay the driver board on the housing ribs. Tool: ESD tweezers. "
    "Part: 1 driver board p15537. After: 1.",
    "Solder transducer leads: solder the two transducer leads to the driver board. Tool: soldering station. "
    "After: 2, 3.",
    "Connect sensor cable: plug the sensor cable into the board header. Tool: connector pliers. "
    "Part: 1 sensor cable p15530. After: 4.",
    "Close housing: fit the sensor cover and drive in the four screws. Tool: torque screwdriver. "
    "Part: 1 sensor cover p15533, 4 M3 screws p15524. After: 5.",
    "Echo test: aim the sensor at the reference plate and check the measured distance. Tool: echo test target. "
    "After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "HHS6 routing"
    ws.append(["Routing sheet: hall height sensor HHS6"])
    ws.append(["Note: handle the target magnets with the non-magnetic tray only."])
    ws.append([])
    for row in HHS6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 42, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ultrasonic height sensor UHS3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the transducer face free of fingerprints.")
    for text in UHS3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind611"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hhs6-routing.xlsx")
    make_docx(DOCS / "uhs3-assembly.docx")
