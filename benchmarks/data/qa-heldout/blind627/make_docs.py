"""Generate the Excel and Word documents of the blind627 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bmc62-routing.xlsx (openpyxl: title row, blank row, step table with op codes 10-80,
numeric `Time (s)` cells and a `Preceding ops` column) and docs/hsp14-assembly.docx (python-docx:
heading, a note paragraph, numbered List Number paragraphs with Tool / Part / After, no times).
The Markdown table (clp27) and the prose text (mcc35) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BMC62_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cap shell", "Place the aluminium cap shell face down in the cap nest.", "cap nest",
     "1 cap shell p15810 (base)", 15, ""),
    (20, "Fit window seal", "Stretch the window seal ring into the groove around the sight window opening.",
     "O-ring pick", "1 window seal ring p15814", 25, "10"),
    (30, "Press sight window", "Press the sight window into the shell until it snaps behind the seal.",
     "arbor press", "1 sight window p15813", 30, "20"),
    (40, "Insert diaphragm", "Lay the rubber diaphragm into the shell, bellows facing out.", "diaphragm pusher",
     "1 rubber diaphragm p15811", 20, "10"),
    (50, "Fit diaphragm plate", "Place the diaphragm plate over the diaphragm, vent notch towards the window.",
     "diaphragm pusher", "1 diaphragm plate p15812", 20, "30; 40"),
    (60, "Pre-fit cap screws", "Push the two M4 cap screws through the shell and slip a sealing washer onto each.",
     "screw setter", "2 M4 cap screws p15806; 2 sealing washers p15816", 35, "50"),
    (70, "Apply logo badge", "Peel the liner and roll the logo badge onto the cap face.", "badge roller",
     "1 logo badge p15815", 15, "60"),
    (80, "Vacuum leak check", "Mount the cap on the test reservoir, pull vacuum and watch for a pressure drop over 10 s.",
     "vacuum leak tester", "", 45, "70"),
]

HSP14_PARAS = [
    "Clamp perch body: clamp the hot-start perch body in the perch fixture. Tool: perch fixture. "
    "Part: 1 hot-start perch body p15817 (base).",
    "Press pivot bushing: press the pivot bushing into the lever bore. Tool: arbor press. "
    "Part: 1 pivot bushing p15801. After: 1.",
    "Insert return spring: drop the return spring into the plunger bore of the perch. Tool: spring hook. "
    "Part: 1 return spring p15818. After: 1.",
    "Mount hot-start lever: set the hot-start lever on the plunger and push the pivot bolt through the bushing. "
    "Tool: pin punch. Part: 1 hot-start lever p15819, 1 pivot bolt p15803. After: 2, 3.",
    "Tighten pivot bolt: torque the pivot bolt into the threaded perch lug. Tool: torque wrench. After: 4.",
    "Fit clamp half: put the clamp half on the perch and start both M6 clamp screws. Tool: hex key. "
    "Part: 1 clamp half p15807, 2 M6 clamp screws p15805. After: 5.",
    "Hot-start function check: pull the lever and check that the plunger lifts and springs back. "
    "Tool: cable pull gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BMC62"
    ws["A1"] = "Routing sheet: front brake master cylinder cap BMC62"
    for r, row in enumerate(BMC62_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hot-start lever perch HSP14 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the plunger bore before step 3.")
    for text in HSP14_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind627"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bmc62-routing.xlsx")
    make_docx(DOCS / "hsp14-assembly.docx")
