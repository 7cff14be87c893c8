"""Generate the Word and Excel documents of the blind331 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clv52-assembly.docx (python-docx: a heading, a note line and numbered work-instruction
paragraphs with After references, no times) and docs/jsk14-routing.xlsx (openpyxl: a title row, a
note row and one step table with op codes 10-80, times in seconds, a Preceding ops column).
The Markdown table (obv27) and the numbered plain-text instruction (afb53) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLV52_PARAS = [
    "Clamp bracket: clamp the actuator bracket in the bench vice, eye upwards. Tool: bench vice. "
    "Part: 1 actuator bracket p10878 (base).",
    "Press pivot bearing: press the nylon bearing into the bracket eye until it is flush. Tool: arbor press. "
    "Part: 1 nylon blade bearing p10861. After: 1.",
    "Screw on clevis: screw the threaded clevis onto the actuator rod end by hand and snug it. "
    "Tool: open-end spanner. Part: 1 threaded clevis p10879. After: 1.",
    "Pin clevis to bracket: push the clevis pin through the clevis and the pivot bearing and secure it with a circlip. "
    "Tool: circlip pliers. Part: 1 clevis pin p10869, 1 circlip p10865. After: 2, 3.",
    "Set rod length: turn the rod until the eye-to-eye length matches the drawing. Tool: vernier caliper. After: 4.",
]

JSK14_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
JSK14_ROWS = [
    (10, "Cut jackshaft", "Saw the jackshaft tube to the length on the order.", "band saw",
     "1 jackshaft tube p10870 (base)", 45, ""),
    (20, "Deburr tube ends", "Deburr both cut ends inside and out.", "deburring tool", "", 20, "10"),
    (30, "Press shaft bearings", "Press a nylon bearing onto each end of the tube.", "bearing press",
     "2 nylon blade bearings p10861", 50, "20"),
    (40, "Clamp drive arms", "Slide the drive arms onto the tube and tighten their clamp bolts.", "torque wrench",
     "2 drive arms p10871; 4 M6 hex bolts p10867", 65, "20"),
    (50, "Fit actuator crank", "Fit the actuator crank arm at the drive end and lock its grub screw.", "hex key",
     "1 actuator crank arm p10872", 35, "30; 40"),
    (60, "Connect push rods", "Connect the drive arms to the damper sections with the push rods and ball joints.",
     "open-end spanner", "2 adjustable push rods p10873; 4 ball joints p10874", 80, "50"),
    (70, "Secure ball joints", "Secure each ball joint stud with a circlip.", "circlip pliers",
     "4 circlips p10865", 30, "60"),
    (80, "Free-play check", "Cycle the linkage through the full stroke and measure the free play at the crank.",
     "feeler gauge", "", 40, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Actuator clevis linkage CLV52 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the clevis pin before fitting.")
    for text in CLV52_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind331"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "JSK14 routing"
    ws.append(["Routing sheet: jackshaft linkage kit JSK14"])
    ws.append(["Cell 4, linkage bench. Check the tube length against the order before starting."])
    ws.append([])
    ws.append(list(JSK14_HEADER))
    for row in JSK14_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "clv52-assembly.docx")
    make_xlsx(DOCS / "jsk14-routing.xlsx")
