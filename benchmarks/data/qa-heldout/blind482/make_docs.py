"""Generate the Excel and Word documents of the blind482 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tpb3-routing.xlsx (openpyxl, title rows and a routing table with op codes, times in
seconds, preceding ops) and docs/fsa5-assembly.docx (python-docx, heading, a note and numbered
paragraphs with tools, parts and predecessors, no times).
The Markdown table (kca7) and the numbered plain-text instruction (bpb8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TPB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load bracket blank", "Place the stamped bracket blank in the bracket nest.", "bracket nest",
     "1 bracket blank p13390 (base)", 15, ""),
    (20, "Press pivot pin", "Press the pivot pin into the bracket boss.", "arbor press",
     "1 pivot pin p13391", 30, "10"),
    (30, "Press pivot bushing", "Press the pivot bushing over the pin collar.", "arbor press",
     "1 pivot bushing p13381", 25, "20"),
    (40, "Stake cam plate", "Set the cam plate on the pivot pin and stake it in place.", "staking tool",
     "1 cam plate p13392", 45, "30"),
    (50, "Mark bracket", "Laser-mark the batch code on the bracket flange.", "marking laser",
     "", 20, "10"),
    (60, "Rivet cover plate", "Rivet the cover plate over the cam with two steel rivets.", "rivet press",
     "1 cover plate p13393; 2 steel rivets p13385", 40, "40; 50"),
    (70, "Grease pivot", "Apply pivot grease to the pin and the bushing.", "grease gun", "", 20, "60"),
    (80, "Swing check", "Swing the bracket through its full range and check the end stop.", "swing gauge",
     "", 35, "70"),
]

FSA5_PARAS = [
    "Clamp stay housing: clamp the stay housing in the arm fixture. Tool: arm fixture. "
    "Part: 1 stay housing p13394 (base).",
    "Insert damper cartridge: push the damper cartridge into the housing bore. Tool: damper insertion jig. "
    "Part: 1 damper cartridge p13382. After: 1.",
    "Mount stay lever: set the stay lever on the housing pivot and drive in the lever pin. Tool: pin punch. "
    "Part: 1 stay lever p13395, 1 lever pin p13396. After: 1.",
    "Couple lever to damper: hook the lever onto the damper piston rod. Tool: assembly pliers. After: 2, 3.",
    "Set lift force: turn the adjusting screw in until the flap holds at mid height. Tool: torque driver. "
    "Part: 1 adjusting screw p13387. After: 4.",
    "Press end caps: press the two end caps onto the housing ends. Tool: rubber mallet. "
    "Part: 2 end caps p13389. After: 5.",
    "Cycle test: open and close the stay 20 times on the test rig. Tool: cycle test rig. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Top pivot bracket TPB3"
    ws["A2"] = "Routing sheet, line 4, issue 2"
    for r, row in enumerate(TPB3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    for col, width in zip("ABCDEFG", (6, 22, 58, 16, 42, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind482"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Flap stay arm FSA5 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the batch label of the damper cartridge before use.")
    for text in FSA5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind482"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tpb3-routing.xlsx")
    make_docx(DOCS / "fsa5-assembly.docx")
