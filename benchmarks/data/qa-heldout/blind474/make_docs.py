"""Generate the Word and Excel documents of the blind474 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tpr9-assembly.docx (python-docx, heading, note line and Word-numbered paragraphs, no times)
and docs/bcr3-routing.xlsx (openpyxl, sheet BCR3: title, note, step table with op codes 10-80, minutes).
The Markdown table (csb7) and the numbered plain-text instruction (mfb6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TPR9_PARAS = [
    "Clamp regulator housing: clamp the forged regulator housing in the vice fixture. Tool: vice fixture. "
    "Part: 1 regulator housing p13254 (base).",
    "Press first-stage seat: press the first-stage valve seat into the inlet bore. Tool: arbor press. "
    "Part: 1 first-stage seat p13255. After: 1.",
    "Fit high-pressure diaphragm: lay the diaphragm in the upper chamber with the bead facing down. "
    "Tool: diaphragm locator. Part: 1 diaphragm p13249. After: 2.",
    "Press second-stage seat: press the second-stage valve seat into the transfer bore. Tool: arbor press. "
    "Part: 1 second-stage seat p13256. After: 1.",
    "Fit low-pressure diaphragm: lay the low-pressure diaphragm over the lower chamber. Tool: diaphragm locator. "
    "Part: 1 low-pressure diaphragm p13257. After: 4.",
    "Close both chambers: drive the six screws through the cover flanges in a cross pattern. Tool: torque wrench. "
    "Part: 6 M4 screws p13245. After: 3, 5.",
    "Insert inlet filter: push the sinter filter into the POL inlet. Tool: filter pusher. "
    "Part: 1 sinter filter p13253. After: 6.",
    "Leak test: pressurise the regulator with nitrogen and spray every joint with leak detector. "
    "Tool: leak test bench. After: 7.",
]

BCR3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Clamp regulator body", "Clamp the regulator body in the vice fixture.", "vice fixture",
     "1 regulator body p13247 (base)", 0.5, None),
    (20, "Press valve seat", "Press the valve seat into the inlet chamber.", "arbor press",
     "1 valve seat p13248", 1, "10"),
    (30, "Fit diaphragm", "Lay the diaphragm on the body flange, bead facing down.", "diaphragm locator",
     "1 diaphragm p13249", 1.5, "20"),
    (40, "Mount bonnet", "Put the control spring on the diaphragm, set the bonnet and drive the four screws.",
     "torque wrench", "1 control spring p13250; 1 bonnet p13251; 4 M4 screws p13245", 2, "30"),
    (50, "Fit canister connector", "Screw the canister connector with its O-ring into the inlet port.",
     "torque wrench", "1 canister connector p13252; 1 O-ring 8x1.5 p13243", 1, "10"),
    (60, "Insert inlet filter", "Push the sinter filter into the connector bore.", "filter pusher",
     "1 sinter filter p13253", 0.5, "50"),
    (70, "Adjust outlet pressure", "Turn the adjusting screw in the bonnet until the gauge reads 30 mbar.",
     "pressure gauge", None, 1.5, "40; 60"),
    (80, "Leak test", "Pressurise the regulator and hold it under water; no bubbles allowed.", "leak test bench",
     None, 2, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Two-stage propane regulator TPR9 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the valve seats and diaphragms free of grease.")
    for text in TPR9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind474"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BCR3"
    ws["A1"] = "Butane canister regulator BCR3 — assembly routing"
    ws["A2"] = "Note: gauge the connector thread at the start of every shift."
    for r, row in enumerate(BCR3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 56, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tpr9-assembly.docx")
    make_xlsx(DOCS / "bcr3-routing.xlsx")
