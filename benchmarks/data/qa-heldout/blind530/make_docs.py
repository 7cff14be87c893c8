"""Generate the Word and Excel documents of the blind530 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mnt4-routing.xlsx (openpyxl: title row, note row, blank row, a step table with op codes,
`Time (s)` numbers and `Preceding ops`) and docs/lst3-assembly.docx (python-docx: heading, a note,
numbered paragraphs with After fields, no times).
The Markdown table (cba8) and the numbered plain-text instruction (rba5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MNT4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp toe housing", "Clamp the toe housing in the housing fixture", "housing fixture",
     "1 toe housing p14180 (base)", 20, ""),
    (20, "Insert main spring", "Compress the main spring and drop it into the housing bore", "spring compressor",
     "1 main spring p14181", 45, "10"),
    (30, "Press pivot pin", "Press the pivot pin through the housing", "arbor press",
     "1 pivot pin p14182", 30, "10"),
    (40, "Fit toe wings", "Set both toe wings on the pivot pin and the spring cup", "wing jig",
     "2 toe wings p14183", 50, "20; 30"),
    (50, "Mount AFD plate", "Fit the anti-friction plate under the toe and drive in its two screws", "torque driver",
     "1 anti-friction plate p14184; 2 M4 screws p14185", 35, "10"),
    (60, "Set adjustment screw", "Turn in the release adjustment screw to the start value", "hex key",
     "1 release adjustment screw p14186", 25, "40"),
    (70, "Screw on cover cap", "Put the cover cap over the spring housing and screw it down", "torque driver",
     "1 cover cap p14187", 30, "50; 60"),
    (80, "Release check", "Measure the lateral release torque on the tester", "release tester", "", 90, "70"),
]

LST3_PARAS = [
    "Mount toe body: clamp the toe body in the housing fixture. Tool: housing fixture. "
    "Part: 1 toe body p14194 (base).",
    "Insert main spring: compress the main spring and seat it in the toe body. Tool: spring compressor. "
    "Part: 1 main spring p14181. After: 1.",
    "Fit toe pins: press the two steel toe pins into the jaws. Tool: arbor press. "
    "Part: 2 toe pins p14195. After: 1.",
    "Grease jaw pivots: apply binding grease to both jaw pivots. Tool: grease gun. "
    "Part: 1 binding grease p14196. After: 2, 3.",
    "Screw on locking lever: fit the locking lever and drive in the two screws. Tool: torque driver. "
    "Part: 1 locking lever p14197, 2 M4 screws p14185. After: 4.",
    "Release check: close the jaws on a test boot insert and measure the release force. Tool: release tester. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "MNT4"
    ws.append(["Routing: multi-norm toe piece MNT4"])
    ws.append(["Torque values as per drawing; check the DIN scale after op 60."])
    ws.append([])
    for row in MNT4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 46, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Low-stack toe piece LST3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the grease off the toe pins' tips.")
    for text in LST3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind530"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "mnt4-routing.xlsx")
    make_docx(DOCS / "lst3-assembly.docx")
