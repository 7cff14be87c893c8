"""Generate the Excel and Word documents of the blind380 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/abn7-routing.xlsx (openpyxl: a title row, a note row, a routing table with Op codes 10-80,
cycle time in seconds, preceding ops) and docs/ftn2-assembly.docx (python-docx: heading, a note paragraph
and a step table without any times). The Markdown table (vjs3) and the prose text (msj6) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ABN7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops")
ABN7_ROWS = [
    (10, "Load nut body", "Set the bronze nut body in the V-block fixture, flange end up.", "V-block fixture",
     "1 bronze nut body p11691 (base)", 20, ""),
    (20, "Press flange", "Press the steel flange onto the shoulder of the nut body.", "arbor press",
     "1 steel flange p11692", 35, "10"),
    (30, "Tap lock screw hole", "Tap the M4 radial hole through flange and body.", "tapping machine",
     "", 45, "20"),
    (40, "Insert preload spring", "Slide the wave spring over the threaded end of the body.", "assembly mandrel",
     "1 wave spring p11693", 25, "10"),
    (50, "Fit split nut half", "Push the split nut half onto the spring and line up the anti-rotation keys.",
     "alignment pin", "1 split nut half p11694", 40, "40"),
    (60, "Lock split half", "Drive the grub screw into the radial hole against the split half.", "torque wrench",
     "1 M4 grub screw p11695", 30, "30; 50"),
    (70, "Thread check", "Screw the go/no-go thread gauge through the nut; no axial play allowed.", "thread gauge",
     "", 50, "60"),
    (80, "Press wiper seals", "Press a felt wiper seal into each end of the nut.", "arbor press",
     "2 felt wiper seals p11696", 55, "70"),
]

FTN2_HEADER = ("No.", "Operation", "Description", "Tools", "Parts", "Predecessors")
FTN2_ROWS = [
    ("1", "Clamp nut housing", "Clamp the steel nut housing in the soft-jaw vise, flange down.", "bench vise",
     "1 nut housing p11697 (base)", ""),
    ("2", "Deburr bore", "Remove the burr from the housing bore and blow out the chips.", "deburring tool", "", "1"),
    ("3", "Press thread insert", "Press the Tr16x4 POM thread insert into the bore up to the collar.",
     "toggle press", "1 POM thread insert p11698", "2"),
    ("4", "Fit grease nipple", "Screw the grease nipple into the side port of the flange.", "open-end wrench",
     "1 grease nipple p11699", "1"),
    ("5", "Secure insert", "Drive the grub screw against the insert so it cannot turn.", "torque wrench",
     "1 M4 grub screw p11695", "3, 4"),
    ("6", "Gauge thread", "Screw the Tr16x4 thread gauge through the insert by hand.", "thread gauge", "", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "ABN7"
    ws["A1"] = "Anti-backlash lead nut ABN7 - assembly routing"
    ws["A2"] = "Note: keep the split halves paired as they come from the machining cell."
    ws.append([])
    ws.append(list(ABN7_HEADER))
    for row in ABN7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 32, 13, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("FTN2 — flanged trapezoidal nut", level=1)
    doc.add_paragraph("Assembly at the nut bench. Check the insert batch before you start.")
    table = doc.add_table(rows=1, cols=len(FTN2_HEADER))
    table.style = "Table Grid"
    for cell, text in zip(table.rows[0].cells, FTN2_HEADER):
        cell.text = text
    for row in FTN2_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind380"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "abn7-routing.xlsx")
    make_docx(DOCS / "ftn2-assembly.docx")
