"""Generate the Word and Excel documents of the blind253 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tmc5-routing.xlsx (openpyxl, title row, blank row, step table with op codes, times in seconds) and
docs/pca7-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (cdc4) and the numbered plain text (sva3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TMC5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load body", "Place the cartridge body in the holding jig", "holding jig",
     "1 cartridge body p4368 (base)", 15, ""),
    (20, "Insert wax element", "Drop the thermostatic wax element into the body", "parts tweezers",
     "1 wax element p4369", 20, "10"),
    (30, "Fit return spring", "Set the return spring over the element piston", "spring hook",
     "1 return spring p4370", 25, "20"),
    (40, "Insert shuttle valve", "Press the shuttle valve into the mixing chamber", "arbor press",
     "1 shuttle valve p4371", 35, "10"),
    (50, "Screw adjusting spindle", "Screw in the adjusting spindle and drive it to the preset stop", "torque driver",
     "1 adjusting spindle p4372", 50, "30; 40"),
    (60, "Fit O-ring", "Roll the O-ring onto the spindle collar", "O-ring installer",
     "1 EPDM O-ring p4365", 20, "50"),
    (70, "Calibrate outlet temperature", "Run hot and cold water and set the mixed outlet temperature at the spindle",
     "calibration rig", "", 90, "60"),
]

PCA7_PARAS = [
    "Mount aerator housing: place the aerator housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 aerator housing p4373 (base).",
    "Insert flow regulator: press the flow regulator into the housing. Tool: arbor press. "
    "Part: 1 flow regulator p4374. After: 1.",
    "Fit mesh screens: lay the two mesh screens on top of the regulator. Tool: screen tweezers. "
    "Part: 2 mesh screens p4375. After: 2.",
    "Fit sealing washer: set the sealing washer into the housing thread. Tool: washer pick. "
    "Part: 1 sealing washer p4376. After: 1.",
    "Snap insert cap: snap the insert cap over the screens until it latches. Tool: assembly fixture. "
    "Part: 1 insert cap p4377. After: 3, 4.",
    "Flow test: run water at test pressure and measure the flow rate. Tool: flow test rig. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: thermostatic mixing cartridge TMC5"])
    ws.append([])
    for row in TMC5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pressure-compensating aerator PCA7 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the regulator flow class on the bin label before you start.")
    for text in PCA7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind253"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tmc5-routing.xlsx")
    make_docx(DOCS / "pca7-assembly.docx")
