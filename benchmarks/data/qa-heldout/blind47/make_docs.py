"""Generate the Word and Excel documents of the blind47 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hmr4-routing.xlsx (openpyxl, title row and a step table, times in seconds as numbers) and
docs/mdu5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times).
The Markdown table (tqs8) and the numbered plain-text document (bmc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HMR4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Mount stator carrier", "Place the stator carrier on the hub fixture", "hub fixture",
     "1 stator carrier p5201 (base)", 40, ""),
    (2, "Press stator", "Press the wound stator onto the stator carrier", "arbor press",
     "1 wound stator p5202", 75, "1"),
    (3, "Fit hall sensor board", "Place the hall sensor board and fix it with three screws", "torque driver",
     "1 hall sensor board p5203; 3 M3 screws p5204", 60, "2"),
    (4, "Press rotor bearings", "Press the two bearings into the rotor housing", "arbor press",
     "1 rotor housing p5205; 2 deep groove bearings p5206", 50, "1"),
    (5, "Insert planetary gear set", "Insert the planetary gear set into the rotor housing", "gear gripper",
     "1 planetary gear set p5207", 90, "4"),
    (6, "Join rotor and stator", "Lower the rotor housing over the stator against the magnet pull", "joining press",
     "", 120, "3; 5"),
    (7, "Fit side cover", "Put on the side cover and drive in the six cover screws", "torque driver",
     "1 side cover p5208; 6 M4 screws p5209", 80, "6"),
    (8, "Seal cable exit", "Press the cable gland seal into the axle cable exit", "seal press",
     "1 cable gland seal p5210", 35, "7"),
    (9, "End-of-line test", "Run the motor on the test bench and check back-EMF and noise", "motor test bench",
     "", 150, "8"),
]

MDU5_PARAS = [
    "Mount left housing half: clamp the left housing half in the housing fixture. Tool: housing fixture. "
    "Part: 1 left housing half p5241 (base).",
    "Insert motor module: lower the motor module into the left housing half. Tool: lifting gripper. "
    "Part: 1 motor module p5242. After: 1.",
    "Install crank axle: press the crank axle with its two bearings through the housing. Tool: arbor press. "
    "Part: 1 crank axle p5243, 2 deep groove bearings p5206. After: 1.",
    "Mount controller board: place the controller board on its posts and drive in the four screws. "
    "Tool: torque driver. Part: 1 controller board p5244, 4 M3 screws p5204. After: 2.",
    "Connect motor phases: plug the three phase wires onto the controller board. Tool: ESD tweezers. After: 3, 4.",
    "Close housing: set the right housing half on and drive in the eight housing screws. Tool: torque driver. "
    "Part: 1 right housing half p5245, 8 housing screws p5246. After: 5.",
    "Leak test: pressurise the closed housing and check the pressure decay. Tool: leak tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "HMR4"
    ws.append(["Rear hub motor HMR4 — assembly routing"])
    ws.append([])
    for row in HMR4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Mid-drive unit MDU5 — assembly instruction", level=1)
    doc.add_paragraph("Note: the motor module is heavy, use the lifting gripper.")
    for text in MDU5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind47"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hmr4-routing.xlsx")
    make_docx(DOCS / "mdu5-assembly.docx")
