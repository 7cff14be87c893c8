"""Generate the Excel and Word documents of the blind601 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/arh5-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes 10-80,
times in seconds, a Predecessors column) and docs/tah3-assembly.docx (python-docx: a heading, a note
paragraph and numbered work-instruction paragraphs, no times). The Markdown routing (ttl7) and the prose
text (arl4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ARH5_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
ARH5_ROWS = [
    (10, "Clamp hinge bracket", "Clamp the hinge bracket in the hinge fixture, eyes horizontal.", "hinge fixture",
     "1 hinge bracket p15367 (base)", 15, ""),
    (20, "Press bronze bushings", "Press one bronze bushing into each bracket eye.", "arbor press",
     "2 bronze bushings p15368", 40, "10"),
    (30, "Fit friction washers", "Place a friction washer on each side of the armrest arm eye.", "assembly tweezers",
     "2 friction washers p15369", 20, "10"),
    (40, "Insert hinge pin", "Line up the arm with the bracket and press the hinge pin through bushings, washers and arm.",
     "arbor press", "1 hinge pin p15370; 1 armrest arm p15371", 35, "20, 30"),
    (50, "Set detent plunger", "Screw the detent plunger into the bracket until it touches the cam on the pin.",
     "hex key", "1 detent plunger p15372", 30, "40"),
    (60, "Fasten lock nut", "Run the lock nut onto the threaded end of the hinge pin and tighten it.", "torque wrench",
     "1 lock nut p15373", 25, "40"),
    (70, "Fit trim cap", "Snap the trim cap over the bracket and the lock nut.", "rubber mallet",
     "1 trim cap p15374", 15, "50, 60"),
    (80, "Swing test", "Swing the arm down and up five times and check that the detent holds in every position.",
     "force gauge", "", 60, "70"),
]

TAH3_PARAS = [
    "Mount arm casting: set the tray arm casting in the hinge fixture and close the clamp. Tool: hinge fixture. "
    "Part: 1 tray arm casting p15375 (base).",
    "Press bronze bushings: press the two bronze bushings into the eye of the arm casting. Tool: arbor press. "
    "Part: 2 bronze bushings p15368. After: 1.",
    "Fit torsion spring: hook the torsion spring over the spring post of the casting. Tool: spring hook. "
    "Part: 1 torsion spring p15376. After: 1.",
    "Insert hinge pin: push the hinge pin through the bushings and the coil of the torsion spring. Tool: arbor press. "
    "Part: 1 hinge pin p15370. After: 2, 3.",
    "Fasten lock nut: run the lock nut onto the hinge pin and tighten it. Tool: torque wrench. "
    "Part: 1 lock nut p15373. After: 4.",
    "Attach tray stop: screw the rubber tray stop to the arm with two countersunk screws. Tool: torque driver. "
    "Part: 1 tray stop p15377, 2 M3 countersunk screws p15366. After: 4.",
    "Cycle test: fold the arm out and back twenty times on the rig and check the spring returns it to the stop. "
    "Tool: cycle test rig. After: 5, 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "ARH5 routing"
    ws.append(["Routing sheet: armrest hinge ARH5"])
    ws.append(["Note: aisle-seat armrest, left and right hand are built the same way."])
    ws.append([])
    ws.append(list(ARH5_HEADER))
    for row in ARH5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 80, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tray arm hinge TAH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: the bushings must be pressed dry, do not oil them.")
    for text in TAH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind601"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "arh5-routing.xlsx")
    make_docx(DOCS / "tah3-assembly.docx")
