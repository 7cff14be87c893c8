"""Generate the Word and Excel documents of the blind397 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fmb8-assembly.docx (python-docx: heading, a note, numbered List Number paragraphs with
Tool / Part / After, no times) and docs/clc6-routing.xlsx (openpyxl: a title row above a step table
with op codes 10-80, times in seconds, Preceding ops). The Markdown table (mra3) and the numbered
plain-text instruction (lpc5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FMB8_PARAS = [
    "Clamp bracket plate: clamp the bracket plate in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 bracket plate p11975 (base).",
    "Press rubber grommets: press the four rubber grommets into the mounting holes of the plate. "
    "Tool: arbor press. Part: 4 rubber grommets p11976. After: 1.",
    "Set boss insert: press the M10 thread insert into the mirror boss. Tool: arbor press. "
    "Part: 1 M10 thread insert p11963. After: 1.",
    "Apply threadlocker: dab threadlocker on the thread of the mirror stem. Tool: dosing pen. "
    "Part: 1 threadlocker p11964. After: 3.",
    "Mount mirror stem: screw the mirror stem into the boss insert over the two spring washers and tighten it. "
    "Tool: nut runner. Part: 1 mirror stem p11977, 2 spring washers p11966. After: 2, 4.",
    "Final inspection: check that all grommets are seated and that the stem stands upright. Tool: angle gauge. "
    "After: 5.",
]

CLC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load clamp body", "Put the clamp body in the clamp fixture, bar bore down.", "clamp fixture",
     "1 clamp body p11967 (base)", 15, None),
    (20, "Press pivot bushing", "Press the bronze pivot bushing into the lever bore.", "arbor press",
     "1 pivot bushing p11968", 25, "10"),
    (30, "Insert clutch lever", "Set the lever blade in the bracket and tap the pivot pin through.", "rubber mallet",
     "1 clutch lever blade p11969; 1 pivot pin p11970", 40, "20"),
    (40, "Screw cable adjuster", "Screw the cable adjuster into the body and back it off two turns.",
     "adjuster spanner", "1 cable adjuster p11971", 30, "10"),
    (50, "Clip clutch switch", "Push the clutch switch into its pocket until it clicks.", "trim pliers",
     "1 clutch switch p11972", 20, "40"),
    (60, "Fit clamp cap", "Place the clamp cap over the bar and tighten both clamp screws.", "torque wrench",
     "1 clamp cap p11973; 2 M6 clamp screws p11974", 50, "30; 50"),
    (70, "Grease pivot", "Work grease into the pivot through the lever gap.", "grease brush", None, 15, "60"),
    (80, "Function check", "Pull the lever through its travel and check the free play and the switch contact.",
     "cable tension gauge", None, 45, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fairing mirror bracket FMB8 — assembly instruction", level=1)
    doc.add_paragraph("Note: work on the padded mat to protect the powder coat.")
    for text in FMB8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind397"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "CLC6"
    ws.append(["Clutch lever clamp CLC6"])
    ws.append([])
    for row in CLC6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fmb8-assembly.docx")
    make_xlsx(DOCS / "clc6-routing.xlsx")
