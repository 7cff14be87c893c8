"""Generate the Excel and PDF documents of the blind623 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/fst8-routing.xlsx (openpyxl: a merged title row, op codes 10-80, times in seconds as numbers,
predecessors by op code) and docs/rst5-work-instruction.pdf (fpdf2: a heading and numbered work
instruction lines, no times, predecessors with "After:").
The Markdown table (svx3) and the numbered plain-text steps (asv6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FST8_ROWS = [
    (10, "Fix tower plate", "Clamp the carbon tower plate in the tower fixture", "tower fixture",
     "1 front tower plate p15746 (base)", 25, None),
    (20, "Press threaded inserts", "Press the two brass threaded inserts into the plate", "arbor press",
     "2 threaded inserts p15749", 50, "10"),
    (30, "Apply thread locker", "Put one drop of thread locker on the thread of each ball stud",
     "thread locker dispenser", None, 20, "10"),
    (40, "Screw in ball studs", "Screw the two shock ball studs into the threaded inserts", "ball stud wrench",
     "2 shock ball studs p15747", 60, "20; 30"),
    (50, "Mount body posts", "Fasten the two body posts in the upper holes of the plate", "hex driver 2.0 mm",
     "2 body posts p15748", 45, "20"),
    (60, "Attach tower brace", "Bolt the tower brace to the plate with four M3 cap screws", "hex driver 2.0 mm",
     "1 tower brace p15750; 4 M3 cap screws p15744", 70, "40; 50"),
    (70, "Measure stud height", "Measure the ball stud height over the plate", "height gauge", None, 35, "60"),
    (80, "Apply batch label", "Print the batch label and stick it on the brace", "label printer",
     "1 batch label p15751", 15, "70"),
]

RST5_LINES = [
    "1. Mount rear tower: Clamp the rear shock tower in the tower fixture. Tool: tower fixture. "
    "Part: 1 rear tower p15752 (base).",
    "2. Press pivot bushings: Press the two pivot bushings into the lower holes. Tool: arbor press. "
    "Part: 2 pivot bushings p15753. After: 1.",
    "3. Screw in ball studs: Screw the two shock ball studs into the outer holes. Tool: ball stud wrench. "
    "Part: 2 shock ball studs p15747. After: 1.",
    "4. Fit wing stays: Fasten the two wing stays to the top of the tower with two M3 cap screws. "
    "Tool: hex driver 2.0 mm. Part: 2 wing stays p15754, 2 M3 cap screws p15744. After: 3.",
    "5. Stick foam bumper: Stick the foam bumper on the back face of the tower and press it down. "
    "Tool: pressure roller. Part: 1 foam bumper p15755. After: 2.",
    "6. Final inspection: Check ball stud alignment and wing stay height against the drawing. "
    "Tool: alignment gauge. After: 4, 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Front shock tower FST8 (rev. C)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in FST8_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 60, 24, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: rear shock tower RST5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    for line in RST5_LINES:
        pdf.multi_cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
        pdf.ln(2)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fst8-routing.xlsx")
    make_pdf(DOCS / "rst5-work-instruction.pdf")
