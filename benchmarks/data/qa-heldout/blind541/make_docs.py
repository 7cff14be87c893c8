"""Generate the Excel and Word documents of the blind541 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fts6-routing.xlsx (openpyxl, title row, note row, a step table with Op codes 10-70,
times in seconds) and docs/hst5-assembly.docx (python-docx, heading, a note line and numbered
paragraphs with After:, no times). The Markdown table (srl4) and the numbered text (rgr2) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FTS6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Cut webbing", "Cut the nylon webbing to 420 mm and seal both ends.", "hot knife",
     "1 nylon webbing p14372 (base)", 25, None),
    (20, "Sew hook-and-loop patches", "Sew the two hook-and-loop patches onto the webbing.", "sewing machine",
     "2 hook-and-loop patches p14373", 90, 10),
    (30, "Fit D-ring", "Loop the webbing end through the D-ring and sew the loop down.", "sewing machine",
     "1 D-ring p14374", 60, 10),
    (40, "Rivet anchor plate", "Rivet the anchor plate to the other strap end.", "rivet press",
     "1 anchor plate p14376; 2 tubular rivets p14375", 35, 30),
    (50, "Mount on footplate", "Screw the anchor plate to the footplate with the two screws.", "torque driver",
     "1 footplate p14377; 2 M5 screws p14378", 40, "20; 40"),
    (60, "Apply size label", "Stick the size label on the footplate.", "label printer",
     "1 size label p14379", 15, 50),
    (70, "Pull test", "Pull the strap with 200 N and check that the seams and rivets hold.", "pull tester",
     None, 45, 60),
]

HST5_PARAS = [
    "Place heel pad: lay the heel pad in the sewing jig, soft side down. Tool: sewing jig. "
    "Part: 1 heel pad p14370 (base).",
    "Sew hook-and-loop patch: sew the hook-and-loop patch onto the pad tongue. Tool: sewing machine. "
    "Part: 1 hook-and-loop patch p14373. After: 1.",
    "Rivet cam buckle: set the cam buckle on the pad wing and set the two rivets. Tool: rivet press. "
    "Part: 1 cam buckle p14371, 2 tubular rivets p14375. After: 1.",
    "Trim threads: cut the loose threads and seal the ends. Tool: hot knife. After: 2.",
    "Screw to heel bracket: fix the heel strap to the heel bracket of the footplate with two screws. "
    "Tool: torque driver. Part: 2 M5 screws p14378. After: 3, 4.",
    "Buckle check: close and open the cam buckle ten times and check it locks every time. "
    "Tool: buckle test jig. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "FTS6"
    ws["A1"] = "Routing sheet: footrest strap FTS6"
    ws["A2"] = "Note: use only black nylon thread."
    for r, row in enumerate(FTS6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 26, 60, 16, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Heel strap HST5 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the thread colour before you start.")
    for text in HST5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind541"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fts6-routing.xlsx")
    make_docx(DOCS / "hst5-assembly.docx")
