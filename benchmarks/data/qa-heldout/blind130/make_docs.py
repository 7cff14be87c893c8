"""Generate the Word and Excel documents of the blind130 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/nbk6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order) and docs/tdw3-routing.xlsx (openpyxl, a title row above a step table, times in seconds).
The Markdown table (bhx4) and the numbered text (ygb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NBK6_PARAS = [
    "Place clamp body: set the clamp body in the clamp fixture. Tool: clamp fixture. "
    "Part: 1 clamp body p1160 (base).",
    "Insert clamp screw: thread the clamp screw into the body by hand, then snug it. Tool: hex key. "
    "Part: 1 clamp screw p1161.",
    "Fit guide pin: press the guide pin into the side hole of the body. Tool: arbor press. "
    "Part: 1 guide pin p1162.",
    "Mount take-up plate: set the take-up plate on the body and drive in the two screws. Tool: torque driver. "
    "Part: 1 take-up plate p1163, 2 M3 screws p1155.",
    "Apply threadlocker: dab threadlocker on the exposed thread of the clamp screw. Tool: dispenser. "
    "Part: 1 threadlocker p1164.",
    "Gauge bore: check the needle bar bore with the pin gauge. Tool: pin gauge.",
]

TDW3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Mount tension stud", "Screw the tension stud into the tension bracket", "stud driver",
     "1 tension bracket p1170 (base); 1 tension stud p1171", 25, None),
    (2, "Fit inner disc", "Slide the inner tension disc onto the stud", "disc tweezers",
     "1 inner disc p1172", 15, "1"),
    (3, "Insert check spring", "Hook the check spring into the slot of the bracket", "spring hook",
     "1 check spring p1173", 35, "1"),
    (4, "Fit outer disc", "Slide the outer tension disc onto the stud against the inner disc", "disc tweezers",
     "1 outer disc p1174", 15, "2"),
    (5, "Set tension spring", "Put the tension spring and the three shim washers over the stud", "spring compressor",
     "1 tension spring p1175; 3 shim washers p1176", 40, "3; 4"),
    (6, "Screw tension nut", "Run the tension nut down the stud to the set mark", "torque driver",
     "1 tension nut p1177", 30, "5"),
    (7, "Fix cover plate", "Fit the cover plate and drive in both screws", "torque driver",
     "1 cover plate p1178; 2 M3 screws p1155", 45, "6"),
    (8, "Measure thread tension", "Pull a test thread through the discs and read the tension", "tension meter",
     None, 90, "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Needle bar clamp NBK6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the clamp screw threads free of oil before step 5.")
    for text in NBK6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind130"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TDW3"
    ws.append(["Tension disc unit TDW3"])
    ws.append([])
    for row in TDW3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "nbk6-assembly.docx")
    make_xlsx(DOCS / "tdw3-routing.xlsx")
