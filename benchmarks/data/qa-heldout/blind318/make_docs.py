"""Generate the Excel and Word documents of the blind318 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/acv8-routing.xlsx (openpyxl: a title row, a step table with op codes 10-70, times in
seconds, predecessors) and docs/wmt6-assembly.docx (python-docx: a heading and numbered
paragraphs, no times). The Markdown table (lcv7) and the numbered plain text (xwm4) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ACV8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load valve housing", "Place the detent valve housing in the valve fixture.", "valve fixture",
     "1 detent valve housing p10648 (base)", 25, ""),
    (20, "Insert detent spool", "Oil the detent spool and push it into the housing bore.", "spool guide",
     "1 detent spool p10649", 40, "10"),
    (30, "Fit O-rings", "Roll the three O-rings into the spool grooves.", "O-ring pick",
     "3 O-rings p10647", 35, "20"),
    (40, "Install detent spring", "Compress the detent spring and drop it in with the two detent balls.",
     "spring compressor", "1 detent spring p10650; 2 detent balls p10651", 55, "10"),
    (50, "Fit detent cap", "Put the detent cap on the housing and tighten both cap screws.", "torque wrench",
     "1 detent cap p10654; 2 cap screws p10645", 30, "30; 40"),
    (60, "Set kick-out pressure", "Turn the adjusting screw in the cap until the spool kicks out at 2500 psi.",
     "hex key", "", 70, "50"),
    (70, "Pressure test", "Cycle the valve on the test bench and check for leaks and clean kick-out.",
     "pressure test bench", "", 120, "60"),
]

WMT6_PARAS = [
    "Clamp wedge plate: clamp the wedge plate in the welding jig, edge down. Tool: welding jig. "
    "Part: 1 wedge plate p10655 (base).",
    "Weld gusset: weld the gusset to the back of the wedge plate. Tool: MIG welder. "
    "Part: 1 gusset p10656. After: 1.",
    "Drill mounting holes: drill the four mounting holes through the base flange. Tool: drill press. After: 1.",
    "Fit wear strips: bolt the two wear strips to the slide face. Tool: hex key. "
    "Part: 2 wear strips p10657, 4 hex bolts M12 p10652. After: 2, 3.",
    "Mount guide shoes: set the two guide shoes on the beam side and bolt them up. Tool: hex key. "
    "Part: 2 guide shoes p10658. After: 4.",
    "Prime the mount: spray one coat of primer over the whole mount. Tool: spray gun. After: 5.",
    "Inspect welds: check the gusset weld with the gauge and look for cracks. Tool: weld gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "ACV8 routing"
    ws["A1"] = "Auto-cycle detent valve ACV8"
    ws.merge_cells("A1:G1")
    ws["A2"] = "Line 3, hydraulics cell"
    for r, row in enumerate(ACV8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Wedge mount WMT6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear welding gloves and a face shield at this station.")
    for text in WMT6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind318"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "acv8-routing.xlsx")
    make_docx(DOCS / "wmt6-assembly.docx")
