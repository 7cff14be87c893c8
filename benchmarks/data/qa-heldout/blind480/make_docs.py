"""Generate the Word and Excel documents of the blind480 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ers8-assembly.docx (python-docx: heading, a note and numbered paragraphs, no times, no
predecessors, so the steps follow document order) and docs/cbs5-routing.xlsx (openpyxl: a title row,
a note row and a step table with op codes 10-70, times in minutes, preceding ops).
The Markdown table (rts4) and the numbered text (cbk7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ERS8_PARAS = [
    "Mount ratchet frame: set the ratchet frame in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 ratchet frame p13340 (base).",
    "Rivet long handle: rivet the long-wide handle to the frame cheeks with two rivets. Tool: rivet press. "
    "Part: 1 long-wide handle p13354, 2 rivets p13343.",
    "Fit pawl spring: hook the pawl spring into the frame slot. Tool: spring hook. Part: 1 pawl spring p13341.",
    "Insert spindle: push the slotted spindle through frame and handle and secure it with the circlip. "
    "Tool: circlip pliers. Part: 1 slotted spindle p13344, 1 circlip p13345.",
    "Thread webbing: feed the endless webbing through the spindle slot, printed side out. Tool: webbing guide. "
    "Part: 1 endless webbing p13355.",
    "Bar-tack tail: bar-tack the webbing tail to the frame bar. Tool: bar-tack sewing machine.",
    "Sew load label: sew the load label onto the webbing next to the frame. Tool: bar-tack sewing machine. "
    "Part: 1 load label p13356.",
    "Release check: close the ratchet on the test rig, tension it and open it three times. Tool: load test rig.",
]

CBS5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Cut webbing", "Cut the webbing to 3 m and heat-seal both ends", "hot knife",
     "1 polyester webbing p13357 (base)", 0.5, ""),
    (20, "Thread cam buckle", "Thread the webbing through the cam buckle, teeth side down", "webbing guide",
     "1 cam buckle p13358", 0.5, "10"),
    (30, "Sew buckle loop", "Bar-tack the webbing loop around the buckle frame bar", "bar-tack sewing machine",
     "", 1.5, "20"),
    (40, "Fit end protector", "Slip the end protector over the loose end and rivet it", "rivet press",
     "1 end protector p13359; 1 rivet p13343", 1, "10"),
    (50, "Print load label", "Print the lot number and load rating on the label", "label printer",
     "1 load label p13356", 0.5, "10"),
    (60, "Sew load label", "Sew the load label onto the webbing below the buckle loop", "bar-tack sewing machine",
     "", 1, "30; 50"),
    (70, "Grip test", "Pull the strap through the cam on the test rig at 150 daN and check that it grips",
     "load test rig", "", 2, "40; 60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Endless ratchet strap ERS8 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the webbing batch label before you start.")
    for text in ERS8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind480"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: cam buckle strap CBS5"
    ws["A2"] = "25 mm endless cam strap, 3 m, LC 125 daN."
    for r, row in enumerate(CBS5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 20, 60, 24, 36, 11, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ers8-assembly.docx")
    make_xlsx(DOCS / "cbs5-routing.xlsx")
