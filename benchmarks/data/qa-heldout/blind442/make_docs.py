"""Generate the Excel and Word documents of the blind442 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cxv3-routing.xlsx (openpyxl, title row and a routing table with op codes 10-80, times in
seconds, predecessors by op code) and docs/eig2-assembly.docx (python-docx, heading, a note and
numbered paragraphs, no times, no predecessors: document order).
The Markdown table (lfg5) and the numbered plain-text list (dpv7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CXV3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp valve body", "Clamp the forged brass valve body in the vice fixture.", "vice fixture",
     "1 CO2 valve body p12720 (base)", 20, None),
    (20, "Insert valve stem", "Push the valve stem with its seat disc into the body bore.", "stem inserter",
     "1 valve stem p12721", 35, "10"),
    (30, "Fit stem O-rings", "Roll the two O-rings onto the stem grooves.", "O-ring cone",
     "2 O-rings 9x1.5 p12722", 40, "20"),
    (40, "Screw in burst disc", "Screw the burst disc holder into the safety port.", "torque wrench",
     "1 burst disc assembly p12723", 45, "10"),
    (50, "Mount actuating lever", "Set the lever on the yoke and drive in the pivot pin.", "pin punch",
     "1 actuating lever p12724; 1 pivot pin p12725", 50, "30; 40"),
    (60, "Attach siphon tube", "Thread the siphon tube into the bottom of the valve body.", "torque wrench",
     "1 siphon tube p12726", 30, "50"),
    (70, "Fit safety pin and seal", "Insert the safety pin through lever and yoke and crimp the tamper seal.",
     "seal crimper", "1 safety pin p12727; 1 tamper seal p12728", 25, "60"),
    (80, "Leak test", "Pressurise to 55 bar with CO2 and check for bubbles in the water tank.", "leak test bench",
     None, 90, "70"),
]

EIG2_PARAS = [
    "Seat gauge body: place the indicator gauge body in the nest fixture. Tool: nest fixture. "
    "Part: 1 indicator gauge body p12738 (base).",
    "Mount indicator dial: lay the green-zone dial on the body and fix it with the two screws. "
    "Tool: torque screwdriver. Part: 1 indicator dial p12739, 2 M2 screws p12732.",
    "Press pointer: press the pointer onto the spiral spring shaft at the recharge mark. Tool: pointer press. "
    "Part: 1 pointer p12735.",
    "Crimp lens: crimp the clear plastic lens onto the body rim. Tool: crimping die.",
    "Calibrate: apply 15 bar and check that the pointer stands in the green zone. Tool: calibration rig.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CXV3"
    ws.append(["CO2 extinguisher valve CXV3"])
    ws.append([])
    for row in CXV3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Extinguisher indicator gauge EIG2 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle dials by their edges only.")
    for text in EIG2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind442"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cxv3-routing.xlsx")
    make_docx(DOCS / "eig2-assembly.docx")
