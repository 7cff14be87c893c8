"""Generate the Excel and Word documents of the blind428 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wps7-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes 10-80,
times in seconds, a Preceding ops column) and docs/wdc6-assembly.docx (python-docx: a heading, a note
paragraph and numbered work-instruction paragraphs with After fields, no times).
The Markdown table (wlk4) and the numbered plain-text instruction (rsp3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WPS7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
WPS7_ROWS = [
    (10, "Load pivot housing", "Place the pivot housing in the housing nest, lever side up.", "housing nest",
     "1 pivot housing p12489 (base)", 20, None),
    (20, "Press sinter bushings", "Press the two sinter bushings into the housing bore from both ends.",
     "bushing press", "2 sinter bushings p12490", 45, 10),
    (30, "Fit shaft seal", "Drive the lip seal into the top recess of the housing, lip facing out.", "seal driver",
     "1 shaft seal p12491", 30, 10),
    (40, "Grease and insert shaft", "Grease the pivot shaft and push it through the bushings and the seal.",
     "grease dispenser", "1 pivot shaft p12492", 40, "20; 30"),
    (50, "Fit thrust washer and circlip", "Put the thrust washer on the shaft end and snap the circlip into its groove.",
     "circlip pliers", "1 thrust washer p12493; 1 circlip p12488", 35, 40),
    (60, "Press drive lever", "Press the drive lever onto the knurled end of the shaft at the marked angle.",
     "lever press", "1 drive lever p12494", 50, 50),
    (70, "Tighten lever nut", "Run the flange nut onto the shaft thread and tighten it to 12 Nm.", "torque wrench",
     "1 M6 flange nut p12487", 30, 60),
    (80, "End play check", "Push and pull the shaft and read the axial end play on the dial gauge.", "dial gauge",
     "", 60, 70),
]

WDC6_PARAS = [
    "Clamp crank plate: clamp the stamped crank plate in the crank fixture, hub bore up. Tool: crank fixture. "
    "Part: 1 crank plate p12498 (base).",
    "Press ball stud: press the ball stud into the outer eye of the crank plate. Tool: ball joint press. "
    "Part: 1 ball stud p12486. After: 1.",
    "Press taper bushing: press the knurled taper bushing into the hub bore. Tool: bushing press. "
    "Part: 1 taper bushing p12499. After: 1.",
    "Stake hub: stake the hub rim over the bushing at three points. Tool: staking punch. After: 3.",
    "Grease ball stud: apply grease to the ball of the stud. Tool: grease gun. After: 2.",
    "Fit flange nut: run the flange nut onto the ball stud thread and tighten it. Tool: torque wrench. "
    "Part: 1 M6 flange nut p12487. After: 4, 5.",
    "Check crank radius: set the crank on the crank gauge and check the radius between hub and ball centre. "
    "Tool: crank gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "WPS7 routing"
    ws.append(["Routing sheet: wiper pivot shaft WPS7"])
    ws.append(["Pivot cell 4. Grease: lithium soap grease from the dispenser only."])
    ws.append([])
    ws.append(list(WPS7_HEADER))
    for row in WPS7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 28, 70, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Wiper drive crank WDC6 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the crank plate part stamp against the order before clamping.")
    for text in WDC6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind428"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wps7-routing.xlsx")
    make_docx(DOCS / "wdc6-assembly.docx")
