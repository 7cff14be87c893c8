"""Generate the Excel and Word documents of the blind494 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tap7-routing.xlsx (openpyxl: a merged title row naming the product, op codes 10-80,
times in seconds, predecessors by op code) and docs/cdd5-assembly.docx (python-docx: heading, a note,
numbered List Number paragraphs with After, no times).
The Markdown table (aap4) and the numbered plain text (cvd8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TAP7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
TAP7_ROWS = [
    (10, "Load twin housing", "Set the twin housing in the pump nest with both chambers up.", "pump nest",
     "1 twin housing p13588 (base)", 25, ""),
    (20, "Mount twin rocker", "Fit the twin rocker arm on the centre pivot pin between the coils.", "pivot press",
     "1 twin rocker arm p13589", 55, "10"),
    (30, "Stretch diaphragms", "Stretch one rubber diaphragm over each rocker cup.", "diaphragm fixture",
     "2 rubber diaphragms p13583", 70, "20"),
    (40, "Route mains cord", "Lead the mains cord through the strain relief and clamp it.", "cord clamp pliers",
     "1 mains cord p13584", 45, "10"),
    (50, "Fit air manifold", "Press the air manifold onto both diaphragm chambers.", "manifold press",
     "1 air manifold p13590", 40, "30"),
    (60, "Insert outlet nozzles", "Push the two outlet nozzles into the manifold ports.", "manifold press",
     "2 outlet nozzles p13591", 30, "50"),
    (70, "Screw cover", "Put the cover on and drive in the six screws.", "torque screwdriver",
     "1 cover p13592; 6 M3 self-tapping screws p13585", 65, "40; 60"),
    (80, "Leak and flow test", "Pressurise both outlets, check for leaks and read the airflow of each outlet.",
     "leak tester", "", 150, "70"),
]

CDD5_PARAS = [
    "Set disc housing: place the disc housing in the assembly fixture, face down. Tool: assembly fixture. "
    "Part: 1 disc housing p13597 (base).",
    "Lay ceramic disc: lay the ceramic disc into the housing recess, smooth side out. Tool: suction lifter. "
    "Part: 1 ceramic disc p13598. After: 1.",
    "Fit duckbill valve: push the duckbill valve into the housing stem. Tool: valve insertion pin. "
    "Part: 1 duckbill valve p13594. After: 1.",
    "Press retaining ring: press the retaining ring over the disc edge until it snaps in. Tool: arbor press. "
    "Part: 1 retaining ring p13599. After: 2.",
    "Bubble test: submerge the diffuser, feed air and check the bubble pattern and that the valve closes. "
    "Tool: leak tester. After: 3, 4.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Twin-outlet air pump TAP7 (rev. A)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(TAP7_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in TAP7_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ceramic disc diffuser CDD5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the ceramic discs dry until the bubble test.")
    for text in CDD5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind494"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tap7-routing.xlsx")
    make_docx(DOCS / "cdd5-assembly.docx")
