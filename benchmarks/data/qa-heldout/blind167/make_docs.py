"""Generate the Word and Excel documents of the blind167 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcb8-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order) and docs/pmc4-routing.xlsx (openpyxl, one sheet with a title row and a step table, times
as text in seconds and minutes). The Markdown table (slh2) and the numbered text (ach3) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCB8_PARAS = [
    "Mount base plate: clamp the box base plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 base plate p8080 (base).",
    "Fit DIN rail: screw the DIN rail to the base plate. Tool: torque driver. "
    "Part: 1 DIN rail p8081, 2 M4 screws p8074.",
    "Snap terminal blocks: snap the twelve terminal blocks onto the DIN rail. Tool: rail clip tool. "
    "Part: 12 terminal blocks p8082.",
    "Install track relay: push the relay socket onto the rail and plug the track relay into it. Tool: relay puller. "
    "Part: 1 relay socket p8084, 1 track relay p8083.",
    "Wire terminals: connect the wire harness between the relay socket and the terminal blocks. Tool: crimp tool. "
    "Part: 1 wire harness p8085.",
    "Fit cable glands: screw the two cable glands into the box wall. Tool: gland spanner. "
    "Part: 2 cable glands p8086.",
    "Close lid: set the lid on the box and tighten the lid screws. Tool: torque driver. "
    "Part: 1 box lid p8087, 4 lid screws p8088.",
    "Insulation test: measure the insulation resistance between the terminals and earth. Tool: insulation tester.",
]

PMC4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    (1, "Clamp crank housing", "Clamp the crank housing in the machine vice", "machine vice",
     "1 crank housing p8060 (base)", "30 s", ""),
    (2, "Press crank bearing", "Press the crank bearing flush into the housing bore", "arbor press",
     "1 crank bearing p8061", "45 s", "1"),
    (3, "Insert crank shaft", "Slide the crank shaft through the bearing until the collar stops", "soft mallet",
     "1 crank shaft p8062", "40 s", "2"),
    (4, "Fit detent springs", "Set the two detent springs into the housing pockets", "spring pliers",
     "2 detent springs p8063", "1 min", "1"),
    (5, "Mount crank handle", "Fit the crank handle on the shaft and tighten the four M8 bolts to spec",
     "torque wrench", "1 crank handle p8064; 4 M8 bolts p8065", "1.5 min", "3; 4"),
    (6, "Drive locking pin", "Drive the locking pin through handle and shaft", "pin punch",
     "1 locking pin p8066", "25 s", "5"),
    (7, "Crank function test", "Turn the crank through its full travel and check the detent force", "force gauge",
     "", "2 min", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Track circuit box TCB8 — assembly instruction", level=1)
    doc.add_paragraph("Note: check that the relay type on the label matches the order.")
    for text in TCB8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind167"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Work instruction: point machine crank PMC4"])
    ws.append([])
    for row in PMC4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tcb8-assembly.docx")
    make_xlsx(DOCS / "pmc4-routing.xlsx")
