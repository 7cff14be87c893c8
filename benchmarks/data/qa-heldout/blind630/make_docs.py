"""Generate the Excel and Word documents of the blind630 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cdt5-routing.xlsx (openpyxl: a title row, a blank row, then the step table with op codes
10-80, times in seconds, a "Preceding ops" column) and docs/fsb9-assembly.docx (python-docx: a heading,
a note paragraph, then numbered work-instruction paragraphs with After references and no times).
The Markdown table (lpd4) and the numbered plain-text document (qfb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CDT5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load drawtube", "Place the drawtube blank in the V-block fixture.", "V-block fixture",
     "1 drawtube blank p15845 (base)", 20, ""),
    (20, "Press tail bushing", "Press the tail bushing onto the lower end of the drawtube.", "arbor press",
     "1 tail bushing p15846", 35, "10"),
    (30, "Fit draw stop", "Screw the draw stop screw through the tail bushing.", "torque driver",
     "1 draw stop screw p15847", 25, "20"),
    (40, "Grease collar thread", "Brush a thin film of focuser grease on the thread of the clamp collar.",
     "grease brush", "", 30, "10"),
    (50, "Insert compression ring", "Set the compression ring into the clamp collar.", "ring pliers",
     "1 compression ring p15848; 1 clamp collar p15849", 40, "40"),
    (60, "Screw clamp collar", "Screw the clamp collar onto the top of the drawtube and tighten the two locking thumb screws.",
     "torque driver", "2 M3 thumb screws p15844", 50, "30; 50"),
    (70, "Attach scale label", "Stick the focus scale label along the drawtube.", "label applicator",
     "1 focus scale label p15850", 15, "60"),
    (80, "Run-out check", "Turn the drawtube on the V-block and read the run-out with the dial gauge.", "dial gauge",
     "", 90, "70"),
]

FSB9_PARAS = [
    "Clamp bracket base: clamp the bracket base in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 bracket base p15851 (base).",
    "Press pivot bushing: press the pivot bushing into the bore of the base. Tool: arbor press. "
    "Part: 1 pivot bushing p15852. After: 1.",
    "Mount upper ring: set the upper ring on the pivot bushing and turn it until it stops. Tool: ring spanner. "
    "Part: 1 upper ring p15854. After: 2.",
    "Fit spring plunger: screw the spring plunger into the side wall of the base. Tool: hex key. "
    "Part: 1 spring plunger p15853. After: 1.",
    "Insert alignment screws: drive the two alignment thumb screws into the upper ring until they touch the plunger. "
    "Tool: screwdriver. Part: 2 nylon-tip thumb screws p15855. After: 3, 4.",
    "Alignment check: mount a test finder and check the adjustment range against the alignment target. "
    "Tool: alignment target. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet — compression-ring drawtube CDT5"])
    ws.append([])
    for row in CDT5_ROWS:
        ws.append(list(row))
    ws.column_dimensions["B"].width = 24
    ws.column_dimensions["C"].width = 70
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Finder scope bracket FSB9 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the bracket base for burrs before clamping.")
    for text in FSB9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind630"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cdt5-routing.xlsx")
    make_docx(DOCS / "fsb9-assembly.docx")
