"""Generate the Excel and Word documents of the blind361 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/phc5-routing.xlsx (openpyxl, one sheet, title rows above a step table with op codes 10-80,
times in seconds, a Predecessors column) and docs/ebs3-assembly.docx (python-docx, heading, a note and
numbered paragraphs with After fields, no times). The Markdown table (obc4) and the numbered plain-text
steps (bks7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PHC5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load hook frame", "Place the forged hook frame in the hook fixture.", "hook fixture",
     "1 hook frame p11367 (base)", 25, ""),
    (20, "Press hook pin", "Set the pintle hook in the frame jaws and press the hook pin through.", "arbor press",
     "1 pintle hook p11368; 1 hook pin p11369", 60, "10"),
    (30, "Grease hook pivot", "Grease the hook pivot through the nipple until fresh grease shows.", "grease gun",
     "", 30, "20"),
    (40, "Fit safety latch", "Place the safety latch and its latch spring on the latch boss.", "spring hook",
     "1 safety latch p11370; 1 latch spring p11364", 40, "10"),
    (50, "Insert cotter pin", "Secure the latch pivot with a cotter pin and bend the legs apart.", "cotter pin pliers",
     "1 cotter pin p11371", 20, "40"),
    (60, "Bolt mounting plate", "Bolt the frame to the drawbar plate with four bolts and lock nuts.", "torque wrench",
     "4 mounting bolts p11365; 4 lock nuts p11366", 90, "30; 50"),
    (70, "Stamp serial number", "Stamp the serial number into the frame web.", "number punch set", "", 35, "60"),
    (80, "Final inspection", "Check that the hook swings freely and the latch snaps shut.", "go/no-go gauge",
     "", 45, "70"),
]

EBS3_PARAS = [
    "Clamp switch body: clamp the switch body in the switch nest. Tool: switch nest. "
    "Part: 1 switch body p11379 (base).",
    "Fit contact spring: set the contact spring in the body pocket. Tool: spring tweezers. "
    "Part: 1 contact spring p11374. After: 1.",
    "Crimp wire leads: crimp a terminal onto each of the three wire leads. Tool: crimping pliers. "
    "Part: 3 wire leads p11377. After: 1.",
    "Solder leads: solder the three leads to the contact spring tabs. Tool: soldering iron. After: 2, 3.",
    "Pot switch cavity: fill the switch cavity with potting resin and let it set. Tool: resin dispenser. After: 4.",
    "Tighten cable gland: screw the cable gland into the body and tighten it over the leads. Tool: torque wrench. "
    "Part: 1 cable gland p11378. After: 4.",
    "Insert pull pin: push the pull pin into the contact gap until it clicks. Tool: pin insertion tool. "
    "Part: 1 pull pin p11375. After: 5, 6.",
    "Continuity test: check that the circuit closes when the pull pin is withdrawn. Tool: continuity tester. "
    "After: 7.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Pintle hook coupler PHC5"
    ws["A2"] = "Routing sheet, line 3. Times are standard times per unit."
    for r, row in enumerate(PHC5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Sealed breakaway switch EBS3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the potting resin at room temperature before use.")
    for text in EBS3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind361"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "phc5-routing.xlsx")
    make_docx(DOCS / "ebs3-assembly.docx")
