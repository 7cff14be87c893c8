"""Generate the Excel and Word documents of the blind355 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pbs3-routing.xlsx (openpyxl: a title row, a step table with op codes 10-80, times in
seconds as numbers, a Total row) and docs/sbs8-assembly.docx (python-docx: a heading, a note and
numbered paragraphs in document order, no predecessors, times in seconds and minutes).
The Markdown table (tir7) and the numbered plain-text document (rir5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PBS3_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PBS3_ROWS = [
    (10, "Weld mounting brackets", "Weld the two mounting brackets to the ends of the mainframe tube.",
     "MIG welding torch", "1 scraper mainframe p11271 (base); 2 mounting brackets p11276", 240, None),
    (20, "Fit blade carrier", "Slide the blade carrier onto the mainframe and pin it.",
     "carrier jig", "1 blade carrier p11273", 60, "10"),
    (30, "Mount blade segments", "Clip the four polyurethane blade segments into the carrier.",
     "rubber mallet", "4 polyurethane blade segments p11272", 120, "20"),
    (40, "Install tensioner spring", "Compress the tensioner spring and set it into its housing on the bracket.",
     "spring compressor", "1 tensioner spring p11274", 90, "10"),
    (50, "Bolt tensioner", "Bolt the tensioner housing to the mounting bracket.",
     "torque wrench", "4 M12 hex bolts p11275", 75, "40"),
    (60, "Set blade pressure", "Turn the tensioner adjuster until the blade pressure matches the chart.",
     "torque wrench", None, 45, "30; 50"),
    (70, "Rivet ID plate", "Rivet the identification plate to the mainframe.",
     "rivet gun", "1 identification plate p11277", 30, "60"),
    (80, "Final inspection", "Check the blade line and the spring preload.",
     "feeler gauge", None, 60, "70"),
]

SBS8_PARAS = [
    "Clamp scraper pole: clamp the scraper pole in the assembly jig. Tool: assembly jig. "
    "Part: 1 scraper pole p11278 (base). Time: 30 s.",
    "Mount blade holders: slide the six blade holders onto the pole. Tool: carrier jig. "
    "Part: 6 blade holders p11266. Time: 2 min.",
    "Insert carbide blades: press a tungsten carbide blade into each holder. Tool: rubber mallet. "
    "Part: 6 carbide blades p11279. Time: 3 min.",
    "Bolt blade holders: bolt each holder to the pole with two bolts. Tool: torque wrench. "
    "Part: 12 M12 hex bolts p11275. Time: 4 min.",
    "Check blade alignment: lay a straightedge across the blade tips and check the gap. Tool: straightedge. "
    "Time: 90 s.",
    "Spray corrosion protection: spray a zinc coating over the pole and the holders. Tool: spray gun. "
    "Time: 2.5 min.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl
    from openpyxl.styles import Font

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PBS3 routing"
    ws["A1"] = "Primary belt scraper PBS3 — assembly routing"
    ws["A1"].font = Font(bold=True, size=14)
    ws.append([])
    ws.append(list(PBS3_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for row in PBS3_ROWS:
        ws.append(list(row))
    ws.append([None, "Total", None, None, None, sum(r[5] for r in PBS3_ROWS), None])
    for col, width in zip("ABCDEFG", (6, 26, 70, 20, 56, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind355"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Secondary belt scraper SBS8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the carbide blades.")
    for text in SBS8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind355"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pbs3-routing.xlsx")
    make_docx(DOCS / "sbs8-assembly.docx")
