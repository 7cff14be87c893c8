"""Generate the Excel and Word documents of the blind570 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cka7-routing.xlsx (openpyxl: a title row, a note row, then a routing table with op
codes 10-70, times in seconds and a Preceding ops column) and docs/cks3-assembly.docx
(python-docx: heading, a note paragraph, numbered work-instruction paragraphs, no times).
The Markdown table (rkn5) and the numbered text (mrk2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CKA7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp crank arm", "Clamp the forged crank arm blank in the crank fixture, spindle bore up.",
     "crank fixture", "1 crank arm blank p14850 (base)", 25, ""),
    (20, "Press pedal insert", "Press the steel pedal thread insert into the pedal eye.",
     "arbor press", "1 pedal thread insert p14851", 40, "10"),
    (30, "Apply thread locker", "Dab thread-locking compound into the spindle bolt thread.",
     "dosing pen", "1 thread locker p14852", 15, "10"),
    (40, "Tighten crank bolt", "Fit the washer, run in the crank bolt and tighten it to 40 Nm.",
     "torque wrench", "1 crank bolt p14854; 1 bolt washer p14855", 50, "30"),
    (50, "Fit dust cap", "Screw the dust cap into the spindle bore over the bolt head.",
     "cap spanner", "1 dust cap p14853", 30, "20; 40"),
    (60, "Apply crank label", "Stick the side label on the outer face of the arm.",
     "label applicator", "1 crank label p14856", 20, "50"),
    (70, "Final inspection", "Gauge the pedal thread and check the dust cap sits flush.",
     "thread gauge", "", 60, "60"),
]

CKS3_PARAS = [
    "Clamp crank arm: clamp the steel crank arm in the crank fixture, pedal eye to the left. "
    "Tool: crank fixture. Part: 1 steel crank arm p14858 (base).",
    "Press pedal insert: press the pedal thread insert into the pedal eye. Tool: arbor press. "
    "Part: 1 pedal thread insert p14851. After: 1.",
    "Press taper bushing: press the square-taper bushing into the spindle bore. Tool: arbor press. "
    "Part: 1 square-taper bushing p14859. After: 1.",
    "Tighten crank bolt: fit the washer, run in the crank bolt and tighten it. Tool: torque wrench. "
    "Part: 1 crank bolt p14854, 1 bolt washer p14855. After: 3.",
    "Fit dust cap: screw the dust cap into the spindle bore. Tool: cap spanner. "
    "Part: 1 dust cap p14853. After: 2, 4.",
    "Thread check: gauge the pedal thread with the go/no-go gauge. Tool: thread gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: aluminium crank arm CKA7"
    ws["A2"] = "Note: torque values per drawing CKA7-02."
    for r, row in enumerate(CKA7_ROWS, start=4):
        for c, val in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=(val if val != "" else None))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Square-taper crank arm CKS3 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the fixture jaws for chips before each batch.")
    for text in CKS3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind570"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cka7-routing.xlsx")
    make_docx(DOCS / "cks3-assembly.docx")
