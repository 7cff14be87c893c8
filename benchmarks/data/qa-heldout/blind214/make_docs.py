"""Generate the Excel and Word documents of the blind214 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ipd4-routing.xlsx (openpyxl, title row above a step table with op codes, seconds) and
docs/ans7-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The numbered text (idc9) and the Markdown table (sps4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IPD4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount latch housing", "Clamp the latch housing in the housing fixture.", "housing fixture",
     "1 latch housing p9780 (base)", 20, ""),
    (20, "Insert latch pawl", "Drop the latch pawl into its pocket in the housing.", "pawl tweezers",
     "1 latch pawl p9781", 35, "10"),
    (30, "Fit torsion spring", "Wind the torsion spring onto the pawl boss and hook its leg.", "spring loading fixture",
     "1 torsion spring p9782", 40, "20"),
    (40, "Install pivot pin", "Press the pivot pin through the housing and the pawl.", "arbor press",
     "1 pivot pin p9783", 25, "10"),
    (50, "Insert sensor magnet", "Push the door sensor magnet into the housing pocket.", "magnet inserter",
     "1 sensor magnet p9784", 30, "10"),
    (60, "Fit release button", "Slide the release button into the guide until it clicks.", "button press",
     "1 release button p9786", 20, "30; 40"),
    (70, "Screw cover plate", "Put the cover plate on and drive in both screws.", "torque driver",
     "1 cover plate p9787; 2 M2 thread-forming screws p9785", 45, "50; 60"),
    (80, "Latch force test", "Measure the release force of the latch on the test stand.", "force gauge",
     "", 60, "70"),
]

ANS7_PARAS = [
    "Mount shield body: seat the needle shield body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 shield body p9798 (base).",
    "Insert shield spring: drop the shield spring into the body bore. Tool: spring loading fixture. "
    "Part: 1 shield spring p9799. After: 1.",
    "Fit locking clips: clip both locking clips onto the body flanges. Tool: clip applicator. "
    "Part: 2 locking clips p9796. After: 1.",
    "Screw end cap: set the end cap over the spring and drive in the four screws. Tool: torque driver. "
    "Part: 1 end cap p9797, 4 M2 thread-forming screws p9785. After: 2, 3.",
    "Apply UDI label: print the UDI label and stick it on the end cap. Tool: label printer. After: 4.",
    "Shield extension test: push the shield back and measure the return force. Tool: force gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Infusion pump door latch IPD4"
    ws["A2"] = "Revision B, clean room class 8"
    for r, row in enumerate(IPD4_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Autoinjector needle shield ANS7 — assembly instruction", level=1)
    for text in ANS7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind214"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ipd4-routing.xlsx")
    make_docx(DOCS / "ans7-assembly.docx")
