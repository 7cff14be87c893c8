"""Generate the Word and Excel documents of the blind475 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/kdb9-work-instruction.docx (python-docx: heading, a note paragraph, Word list-numbered
paragraphs `Operation: description. Tool: .. Part: .. After: ..`, no times) and
docs/tre6-routing.xlsx (openpyxl: sheet `Routing`, a merged bold title row, op codes 10-80,
`Time (s)` as numbers, `Preceding ops` by op code).
The Markdown table (kns4) and the numbered text (tra2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KDB9_PARAS = [
    "Clamp brake knuckle: clamp the disc brake knuckle casting in the knuckle fixture. "
    "Tool: knuckle fixture. Part: 1 disc brake knuckle casting p13268 (base).",
    "Press kingpin bushings: press both kingpin bushings into the upper and lower bosses. "
    "Tool: arbor press. Part: 2 kingpin bushings p13261. After: 1.",
    "Bolt steering arm: bolt the steering arm to the knuckle flange. "
    "Tool: torque wrench. Part: 1 steering arm p13271. After: 1.",
    "Fit kingpin: drive the kingpin through the bushings. "
    "Tool: brass drift. Part: 1 kingpin p13270. After: 2.",
    "Fit caliper bolts: thread the two caliper mounting bolts into the caliper ears and torque them. "
    "Tool: torque wrench. Part: 2 caliper mounting bolts p13269. After: 3, 4.",
    "Install grease fitting: screw the grease fitting into the kingpin boss. "
    "Tool: socket wrench. Part: 1 grease fitting p13262. After: 5.",
    "Grease kingpin: pump grease through the fitting until it shows at both bushings. "
    "Tool: grease gun. After: 6.",
]

TRE6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load housing", "Place the tie rod end housing in the rod end fixture", "rod end fixture",
     "1 tie rod end housing p13272 (base)", 25, ""),
    (20, "Press ball seat", "Press the ball seat bearing into the housing socket", "ball joint press",
     "1 ball seat bearing p13274", 40, "10"),
    (30, "Insert ball stud", "Drop the ball stud into the ball seat", "rod end fixture",
     "1 ball stud p13273", 35, "20"),
    (40, "Screw in grease fitting", "Thread the grease fitting into the top of the housing", "socket wrench",
     "1 grease fitting p13262", 18, "10"),
    (50, "Fit retaining ring", "Snap the retaining ring into the housing groove to close the socket",
     "snap ring pliers", "1 retaining ring p13276", 30, "30, 40"),
    (60, "Fill grease", "Grease the socket through the fitting", "grease gun", "", 22, "50"),
    (70, "Install dust boot", "Push the dust boot over the ball stud until it seats", "boot installer",
     "1 dust boot p13275", 28, "60"),
    (80, "Fit castle nut", "Run the castle nut onto the stud and fit the cotter pin", "torque wrench",
     "1 castle nut p13263; 1 cotter pin p13264", 45, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Golf cart disc brake knuckle KDB9 — work instruction", level=1)
    doc.add_paragraph("Note: keep the caliper ears free of paint overspray.")
    for text in KDB9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind475"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: golf cart outer tie rod end TRE6"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    for r, row in enumerate(TRE6_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 58, 18, 40, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "kdb9-work-instruction.docx")
    make_xlsx(DOCS / "tre6-routing.xlsx")
