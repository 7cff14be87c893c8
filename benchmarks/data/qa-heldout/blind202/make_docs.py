"""Generate the Word and Excel documents of the blind202 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fli6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/rcl7-routing.xlsx (openpyxl, one sheet, a title row and
a step table with op codes, cycle time in seconds and preceding ops).
The Markdown table (ktb2) and the numbered plain text (sph9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FLI6_PARAS = [
    "Clamp lid frame: clamp the lid frame in the interlock fixture. Tool: interlock fixture. "
    "Part: 1 lid frame p9260 (base).",
    "Grease rod channel: spread a thin bead of grease along the rod channel. Tool: grease dispenser. "
    "Part: 1 food-grade grease p9272.",
    "Insert actuator rod: slide the actuator rod into the greased channel. Tool: rod guide. "
    "Part: 1 actuator rod p9261.",
    "Fit return spring: hook the return spring between the rod and the frame post. Tool: spring hook. "
    "Part: 1 return spring p9262.",
    "Snap latch cam: snap the latch cam onto the end of the actuator rod. Tool: snap press. "
    "Part: 1 latch cam p9263.",
    "Seat safety switch: place the safety microswitch in its pocket under the cam. Tool: ESD tweezers. "
    "Part: 1 safety microswitch p9264.",
    "Interlock function test: close a test bowl lid and check that the switch closes only when the lid locks. "
    "Tool: continuity tester.",
]

RCL7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Place inner lid", "Set the inner lid face down in the lid nest", "lid nest",
     "1 inner lid p9250 (base)", 15, ""),
    (20, "Fit lid gasket", "Work the silicone lid gasket into the groove of the inner lid", "gasket roller",
     "1 lid gasket p9251", 50, "10"),
    (30, "Insert steam valve", "Push the steam valve body into the vent opening", "snap press",
     "1 steam valve body p9252", 25, "10"),
    (40, "Fit valve weight", "Drop the valve weight onto the valve stem", "tweezers",
     "1 valve weight p9253", 10, "30"),
    (50, "Grease hinge seats", "Grease both hinge seats of the inner lid", "grease dispenser",
     "1 food-grade grease p9272", 20, "10"),
    (60, "Mount outer lid", "Join the outer lid to the inner lid and drive in the three screws", "torque driver",
     "1 outer lid p9255; 3 M3.5 screws p9270", 40, "20; 40"),
    (70, "Press hinge pin", "Press the hinge pin and the torsion spring through the hinge seats", "arbor press",
     "1 hinge pin p9254; 1 torsion spring p9256", 35, "50; 60"),
    (80, "Leak check", "Close the lid on the test pot and check the gasket for steam leaks", "leak tester",
     "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Food processor lid interlock FLI6 — work instruction", level=1)
    doc.add_paragraph("Note: the microswitch is ESD sensitive, wear the wrist strap.")
    for text in FLI6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind202"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "RCL7"
    ws.append(["Rice cooker lid RCL7 — assembly routing"])
    ws.append([])
    for row in RCL7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 20, 60, 18, 40, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fli6-assembly.docx")
    make_xlsx(DOCS / "rcl7-routing.xlsx")
