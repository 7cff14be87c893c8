"""Generate the Excel and Word documents of the blind132 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fmb2-routing.xlsx (openpyxl, a title row and a step table with op codes 10-90, times in
seconds, a Predecessors column) and docs/tsw6-assembly.docx (python-docx, heading and numbered
paragraphs, no times). The Markdown table (ptx4) and the numbered text (lpf8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FMB2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load meter body", "Place the flow meter body in the body fixture", "body fixture",
     "1 meter body p1230 (base)", 20, ""),
    (20, "Press measuring tube", "Press the lined measuring tube through the body with its two O-rings",
     "arbor press", "1 measuring tube p1231; 2 O-rings p1215", 60, "10"),
    (30, "Fit magnet coils", "Mount the two magnet coils on the measuring tube", "coil jig",
     "2 magnet coils p1232", 75, "20"),
    (40, "Set electrodes", "Screw the two measuring electrodes into the tube wall", "electrode wrench",
     "2 electrodes p1233", 50, "20"),
    (50, "Wire coils and electrodes", "Solder the coil and electrode wires to the connection board",
     "soldering iron", "1 connection board p1234", 120, "30; 40"),
    (60, "Bolt process flanges", "Bolt the two process flanges to the body ends", "torque wrench",
     "2 process flanges p1235", 90, "10"),
    (70, "Fit converter housing", "Set the converter housing on the neck and tighten its four screws",
     "torque driver", "1 converter housing p1236; 4 M4 screws p1216", 45, "50"),
    (80, "Pressure test", "Fill the body with water at test pressure and check for leaks", "leak tester",
     "", 180, "60; 70"),
    (90, "Wet calibration", "Run the meter on the calibration rig and write the factor on the label",
     "flow calibration rig", "1 calibration label p1237", 240, "80"),
]

TSW6_PARAS = [
    "Clamp thermowell: clamp the thermowell in the bench vice, thread up. Tool: bench vice. "
    "Part: 1 thermowell p1240 (base).",
    "Dose heat paste: dose heat transfer paste into the tip of the thermowell bore. Tool: dispensing syringe. "
    "Part: 1 heat transfer paste p1242. After: 1.",
    "Screw on neck tube: screw the extension neck tube onto the thermowell thread. Tool: pipe wrench. "
    "Part: 1 neck tube p1243. After: 1.",
    "Insert measuring insert: push the Pt100 measuring insert through the neck tube down to the bore tip. "
    "Tool: insertion gauge. Part: 1 Pt100 measuring insert p1241, 2 insert springs p1244. After: 2, 3.",
    "Mount connection head: fit the connection head on the neck tube and screw in the cable gland. "
    "Tool: open-end wrench. Part: 1 connection head p1245, 1 cable gland p1217. After: 4.",
    "Crimp lead wires: crimp the insert lead wires and land them on the head transmitter. Tool: crimping tool. "
    "Part: 1 head transmitter p1246. After: 5.",
    "Close head lid: screw the lid onto the connection head. Tool: lid spanner. Part: 1 head lid p1247. After: 6.",
    "Insulation test: measure the insulation resistance between the leads and the thermowell. "
    "Tool: insulation tester. After: 7.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "FMB2"
    ws.append(["Routing sheet: flow meter body FMB2"])
    ws.append([])
    for row in FMB2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Thermowell sensor TSW6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the Pt100 insert in its sleeve until step 4.")
    for text in TSW6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind132"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fmb2-routing.xlsx")
    make_docx(DOCS / "tsw6-assembly.docx")
