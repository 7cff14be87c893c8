"""Generate the PDF and Excel documents of the blind412 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/skl4-work-instruction.pdf (fpdf2: title, a note line, a ruled step table with op codes
10-70, times in seconds, preceding ops) and docs/ica5-routing.xlsx (openpyxl: sheet "ICA5", a title
row, a blank row, a step table with op codes 10-70 and predecessors, no times).
The Markdown table (fdl7) and the numbered plain-text instruction (bca3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SKL4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Load perch", "Place the forged shorty perch in the lever fixture", "lever fixture",
     "1 shorty perch p12229 (base)", "15", ""),
    ("20", "Press pivot bushing", "Press the pivot bushing into the perch bore", "arbor press",
     "1 pivot bushing p12221", "35", "10"),
    ("30", "Fit nipple insert", "Push the cable nipple insert into the shorty blade", "pin pusher",
     "1 shorty blade p12230; 1 nipple insert p12231", "30", "10"),
    ("40", "Mount blade", "Set the blade into the perch and push the pivot bolt through", "lever fixture",
     "1 pivot bolt p12222", "45", "20; 30"),
    ("50", "Torque pivot nut", "Run the pivot nut on and torque it to 5 N m", "torque driver",
     "1 pivot nut p12227", "35", "40"),
    ("60", "Fit end cap", "Tap the anodised end cap onto the blade tip", "rubber mallet",
     "1 end cap p12232", "20", "40"),
    ("70", "Lever play check", "Measure the free play at the blade tip", "play gauge", "", "60", "50; 60"),
]

ICA5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Predecessors"),
    (10, "Load housing", "Put the inline housing in the adjuster nest.", "adjuster nest",
     "1 inline housing p12237 (base)", None),
    (20, "Insert adjuster sleeve", "Slide the adjuster sleeve into the housing.", "sleeve pusher",
     "1 adjuster sleeve p12238", "10"),
    (30, "Grease sleeve thread", "Brush grease over the sleeve thread.", "grease brush", None, "20"),
    (40, "Fit lock rings", "Run a lock ring onto each end of the housing.", "pin spanner",
     "2 lock rings p12235", "10"),
    (50, "Screw in cable ferrules", "Screw the two cable ferrules into the sleeve ends and tighten them.",
     "torque driver", "2 cable ferrules p12239", "30; 40"),
    (60, "Fit dust boots", "Pull a dust boot over each ferrule end.", "boot pick", "2 dust boots p12236", "50"),
    (70, "Pull test", "Load the adjuster to 300 N on the pull tester and check it holds.", "pull tester",
     None, "60"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: shorty clutch lever SKL4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: use the blue lever fixture insert for shorty perches.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 82, 32, 62, 18, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SKL4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "ICA5"
    ws["A1"] = "Inline cable adjuster ICA5 — routing sheet"
    for r, row in enumerate(ICA5_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind412"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "skl4-work-instruction.pdf")
    make_xlsx(DOCS / "ica5-routing.xlsx")
