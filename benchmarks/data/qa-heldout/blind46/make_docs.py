"""Generate the Word and Excel documents of the blind46 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crs7-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order) and docs/hms2-routing.xlsx (openpyxl, one sheet with a title line and a routing table,
op codes 10-80, times in seconds, a Preceding ops column).
The Markdown table (vbc4) and the numbered text (cdp3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRS7_PARAS = [
    "Clamp front housing: clamp the front housing face down in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 front housing p5121 (base).",
    "Insert light pipe: press the light pipe into the display window. Tool: ESD tweezers. "
    "Part: 1 light pipe p5122.",
    "Mount NDIR sensor: place the NDIR sensor module on the main board and solder its pins. Tool: soldering station. "
    "Part: 1 NDIR sensor module p5123, 1 main board p5124.",
    "Crimp supply leads: crimp the supply leads and push them into the terminal block. Tool: crimping pliers. "
    "Part: 1 terminal block p5107.",
    "Snap board into housing: snap the main board into the front housing until both latches click. "
    "Tool: snap fixture.",
    "Flash firmware: connect the programming adapter to the board header and load the firmware. "
    "Tool: programming adapter.",
    "Fit back cover: fit the back cover and tighten the two cover screws. Tool: torque driver. "
    "Part: 1 back cover p5126, 2 cover screws p5127.",
    "Apply type label: print the type label and stick it on the back cover. Tool: label printer. "
    "Part: 1 type label p5128.",
    "Calibrate CO2 reading: expose the sensor to the reference test gas and store the offset. "
    "Tool: gas test chamber.",
]

HMS2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load housing base", "Place the housing base in the nest", "housing nest",
     "1 housing base p5111 (base)", 15, ""),
    (20, "Insert sensing element", "Fit the capacitive humidity element into the probe tube", "element gripper",
     "1 humidity element p5112", 50, "10"),
    (30, "Seal probe tube", "Press the O-ring seal onto the probe tube", "seal press",
     "1 O-ring seal p5113", 25, "20"),
    (40, "Mount setpoint dial", "Fit the potentiometer and push the setpoint dial onto its shaft", "dial press",
     "1 potentiometer p5115; 1 setpoint dial p5114", 30, "10"),
    (50, "Solder element leads", "Solder the element leads and the potentiometer to the circuit board",
     "soldering iron", "1 circuit board p5116", 70, "30; 40"),
    (60, "Fit lid", "Put the lid on and drive in the three screws", "torque driver",
     "1 lid p5117; 3 M3 screws p5104", 40, "50"),
    (70, "Apply rating label", "Print the rating label and stick it on the lid", "label printer",
     "1 rating label p5118", 15, "60"),
    (80, "Calibration check", "Compare the reading with the reference hygrometer in the climate chamber",
     "reference hygrometer", "", 120, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Room carbon dioxide sensor CRS7 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap at this station.")
    for text in CRS7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind46"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Duct humidistat HMS2"])
    ws.append([])
    for row in HMS2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "crs7-assembly.docx")
    make_xlsx(DOCS / "hms2-routing.xlsx")
