"""Generate the Excel and Word documents of the blind409 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/drh4-routing.xlsx (openpyxl, title rows and a step table with op codes, times in seconds,
preceding ops) and docs/gpn3-assembly.docx (python-docx, heading, a note line and numbered
paragraphs, no times). The Markdown table (glb6) and the numbered plain text (pdh5) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DRH4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load housing base", "Place the die-cast housing base in the housing nest.", "housing nest",
     "1 housing base p12166 (base)", 20, None),
    (20, "Insert driver board", "Set the driver board onto the standoffs of the base.", "board gripper",
     "1 driver board p12167", 35, "10"),
    (30, "Apply thermal pad", "Stick the thermal pad onto the heat spreader boss of the base.", "pad applicator",
     "1 thermal pad p12168", 25, "10"),
    (40, "Screw driver board", "Fasten the driver board to the standoffs with four screws.", "torque driver",
     "4 M3 screws p12164", 40, "20; 30"),
    (50, "Fit cable gland", "Screw the cable gland into the mains entry hole.", "gland wrench",
     "1 cable gland p12169", 30, "10"),
    (60, "Insert gasket", "Press the silicone gasket into the lid groove of the base.", "gasket roller",
     "1 silicone gasket p12170", 45, "40; 50"),
    (70, "Snap housing lid", "Put the housing lid on and press until all latches engage.", "lid press",
     "1 housing lid p12171", 50, "60"),
    (80, "Hi-pot test", "Apply the test voltage between the mains terminals and the housing.", "hipot tester",
     None, 60, "70"),
]

GPN3_PARAS = [
    "Place panel frame: lay the aluminium panel frame face down in the panel fixture. Tool: panel fixture. "
    "Part: 1 panel frame p12172 (base).",
    "Apply thermal pad: stick the thermal pad onto the frame centre. Tool: pad applicator. "
    "Part: 1 thermal pad p12168. After: 1.",
    "Mount LED board: place the LED board on the thermal pad and clip it in. Tool: ESD tweezers. "
    "Part: 1 LED board p12173. After: 2.",
    "Fit driver module: bolt the driver module to the frame back with four screws. Tool: torque driver. "
    "Part: 1 driver module p12174, 4 M3 screws p12164. After: 1.",
    "Connect wiring harness: plug the wiring harness between the driver module and the LED board. "
    "Tool: crimping pliers. Part: 1 wiring harness p12175. After: 3, 4.",
    "Fit diffuser plate: lower the diffuser plate into the frame and lock the clips. Tool: suction lifter. "
    "Part: 1 diffuser plate p12176. After: 5.",
    "Light test: power the panel and measure the photon flux at the diffuser. Tool: PAR meter. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: grow light driver housing DRH4"])
    ws.append(["Rev. 3, line L2, potting-free version"])
    ws.append([])
    for row in DRH4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("LED grow panel GPN3 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the diffuser plate with gloves only.")
    for text in GPN3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind409"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "drh4-routing.xlsx")
    make_docx(DOCS / "gpn3-assembly.docx")
