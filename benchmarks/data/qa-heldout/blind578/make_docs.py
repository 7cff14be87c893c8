"""Generate the Excel and Word documents of the blind578 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bpg3-routing.xlsx (openpyxl, a title line, a note line and one step table with op codes
10-80, times in seconds, a Preceding ops column) and docs/dpg6-assembly.docx (python-docx, a heading
and Word-numbered paragraphs with Tool / Part / After fields, no times).
The Markdown table (fvh8) and the prose text (wch2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BPG3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place gauge case", "Put the gauge case face up in the gauge nest.", "gauge nest",
     "1 gauge case p14990 (base)", 15, None),
    (20, "Fit Bourdon tube", "Pass the Bourdon tube socket through the case bottom and tighten its nut.",
     "torque wrench", "1 Bourdon tube p14991", 60, "10"),
    (30, "Mount movement", "Screw the movement onto the tube socket.", "screwdriver",
     "1 movement p14992; 2 M3 screws p14996", 75, "20"),
    (40, "Hook in link", "Hook the link between the tube tip and the movement sector.", "link pliers",
     None, 40, "30"),
    (50, "Fit dial", "Lay the dial on the dial posts and fix it.", "screwdriver",
     "1 dial p14994; 2 M3 screws p14996", 35, "10"),
    (60, "Press on pointer", "Press the pointer onto the movement pinion at the zero mark.", "pointer press",
     "1 pointer p14993", 20, "40; 50"),
    (70, "Calibrate", "Compare the reading against the reference gauge at 0, 50 and 100 % and adjust the link.",
     "calibration bench", None, 180, "60"),
    (80, "Fit window", "Set the window in the case and turn the bayonet ring until it snaps.", "bayonet ring tool",
     "1 window p14995", 25, "70"),
]

DPG6_PARAS = [
    "Clamp gauge housing: clamp the gauge housing in the assembly fixture, chambers facing up. "
    "Tool: assembly fixture. Part: 1 gauge housing p14997 (base).",
    "Fit diaphragm capsules: place one diaphragm capsule in the high pressure chamber and one in the low "
    "pressure chamber. Tool: capsule tweezers. Part: 2 diaphragm capsules p14998. After: 1.",
    "Close pressure chambers: put the chamber covers on and tighten the cover screws crosswise. "
    "Tool: torque wrench. Part: 2 chamber covers p14999, 4 M3 screws p14996. After: 2.",
    "Mount movement: screw the movement onto the housing front. Tool: screwdriver. "
    "Part: 1 movement p14992. After: 1.",
    "Fit dial: set the dial on the movement posts and fix it. Tool: screwdriver. "
    "Part: 1 dial p14994. After: 4.",
    "Press on pointer: press the pointer onto the movement pinion at the zero mark. Tool: pointer press. "
    "Part: 1 pointer p14993. After: 3, 5.",
    "Calibrate span: apply the test differential pressure and check the pointer at zero and full span. "
    "Tool: calibration bench. After: 6.",
    "Fit window: set the window in the housing and turn the bayonet ring until it snaps. "
    "Tool: bayonet ring tool. Part: 1 window p14995. After: 7.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: Bourdon tube pressure gauge BPG3"])
    ws.append(["Note: handle the Bourdon tube by the socket only."])
    ws.append([])
    for row in BPG3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 70, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind578"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Differential pressure gauge DPG6 — assembly instruction", level=1)
    for text in DPG6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind578"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bpg3-routing.xlsx")
    make_docx(DOCS / "dpg6-assembly.docx")
