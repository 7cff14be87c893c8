"""Generate the Word and Excel documents of the blind501 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/ccx3-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-70, times in seconds, preceding ops) and docs/dlr9-assembly.docx (python-docx: heading, a note
and Word-numbered paragraphs, no times, no predecessors, so the steps follow document order).
The Markdown table (dpl5) and the numbered plain-text steps (cgc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CCX3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Load clamp base", "Set the clamp base in the clamp nest, slots up.", "clamp nest",
     "1 clamp base p13710 (base)", 10, ""),
    (20, "Press threaded insert", "Heat-press the brass threaded insert into the boss of the base.",
     "heat staking press", "1 brass threaded insert p13713", 35, "10"),
    (30, "Fit cable inserts", "Push the two rubber cable inserts into the cable channels.", "insert pusher",
     "2 rubber cable inserts p13711", 20, "10"),
    (40, "Place clamp cover", "Lay the clamp cover over the inserts and align the bolt holes.", "clamp nest",
     "1 clamp cover p13712", 15, "20; 30"),
    (50, "Drive clamp bolts", "Drive both clamp bolts into the threaded insert and torque them to 3 Nm.",
     "torque wrench", "2 M4 clamp bolts p13706", 30, "40"),
    (60, "Apply batch label", "Print the batch label and stick it on the cover.", "label printer",
     "1 batch label p13714", 12, "40"),
    (70, "Final inspection", "Check the cover gap with the gauge and the torque mark on both bolts.",
     "go/no-go gauge", "", 25, "50; 60"),
]

DLR9_PARAS = [
    "Mount housing: clamp the remote housing in the assembly fixture, bores up. Tool: assembly fixture. "
    "Part: 1 remote housing p13715 (base).",
    "Press bushings: press the two pivot bushings into the housing bores. Tool: bushing press. "
    "Part: 2 pivot bushings p13701.",
    "Press cartridge bearing: press the sealed cartridge bearing onto the pivot boss. Tool: bearing press. "
    "Part: 1 cartridge bearing p13717.",
    "Fit paddle: slide the paddle over the bearing and line it up with the bushings. Tool: assembly fixture. "
    "Part: 1 paddle p13716.",
    "Set cable anchor: turn the M3 set screw into the cable anchor of the paddle. Tool: 2.5 mm hex key. "
    "Part: 1 M3 set screw p13708.",
    "Attach mount adapter: bolt the mount adapter to the housing and tighten it to 2 Nm. Tool: torque wrench. "
    "Part: 1 mount adapter p13718.",
    "Lever action test: work the paddle through its full stroke on the rig and check the return. "
    "Tool: lever test rig.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Frame cable clamp CCX3"])
    ws.append(["Two-cable down-tube clamp, glass-filled nylon. Revision B."])
    for row in CCX3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Dropper remote lever DLR9 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the bearing in its bag until step 3.")
    for text in DLR9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind501"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ccx3-routing.xlsx")
    make_docx(DOCS / "dlr9-assembly.docx")
