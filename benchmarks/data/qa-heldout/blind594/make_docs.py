"""Generate the Word and Excel documents of the blind594 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ssk8-assembly.docx (python-docx: heading, a note, numbered paragraphs with After, no times)
and docs/bcl2-routing.xlsx (openpyxl: sheet "Routing", merged title row, blank row, step table with
op codes 10-70, Time (s) as numbers, Preceding ops).
The Markdown table (hsl4) and the prose text (bsc6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SSK8_PARAS = [
    "Clamp stop body: clamp the sash stop body in the housing fixture. Tool: housing fixture. "
    "Part: 1 sash stop body p15252 (base).",
    "Insert stop plunger: push the stop plunger into the body bore, chamfer first. Tool: plunger press. "
    "Part: 1 stop plunger p15253. After: 1.",
    "Fit compression spring: drop the compression spring into the bore behind the plunger. Tool: spring hook. "
    "Part: 1 compression spring p15254. After: 2.",
    "Mount release lever: set the release lever on its pivot and press the pivot pin through. Tool: arbor press. "
    "Part: 1 release lever p15255, 1 pivot pin p15256. After: 1.",
    "Screw end cap: close the bore with the end cap and drive in the two screws. Tool: torque screwdriver. "
    "Part: 1 end cap p15257, 2 M4 pan-head screws p15245. After: 3, 4.",
    "Apply warning label: stick the warning label on the lever face. Tool: label applicator. "
    "Part: 1 warning label p15246. After: 5.",
    "Stop test: raise the dummy sash and check that the plunger stops it at 500 mm. Tool: sash test frame. "
    "After: 6.",
]

BCL2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load clip blank", "Place the stainless clip blank in the bending fixture.", "bending fixture",
     "1 stainless clip blank p15247 (base)", 12, None),
    (20, "Press rivet nut", "Press the M4 rivet nut into the clip tab.", "rivet nut press",
     "1 M4 rivet nut p15248", 18, "10"),
    (30, "Insert spring tongue", "Slide the spring tongue into the slot of the clip.", "needle-nose pliers",
     "1 spring tongue p15249", 22, "10"),
    (40, "Crimp tabs", "Crimp the two clip tabs over the spring tongue.", "crimping pliers",
     None, 16, "30"),
    (50, "Fit bumpers", "Push the two EPDM bumpers onto the clip legs.", "arbor press",
     "2 EPDM bumpers p15250", 24, "20; 40"),
    (60, "Screw to bracket", "Fix the clip to the baffle bracket with two screws.", "torque screwdriver",
     "1 baffle bracket p15251; 2 M4 pan-head screws p15245", 35, "50"),
    (70, "Pull-off test", "Pull the clip with 50 N and check that it holds.", "force gauge",
     None, 30, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Sash stop lock SSK8 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the dummy sash clear of the press while working.")
    for text in SSK8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind594"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Baffle clip BCL2 — routing sheet"
    ws.merge_cells("A1:G1")
    for r, row in enumerate(BCL2_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 50, 20, 46, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ssk8-assembly.docx")
    make_xlsx(DOCS / "bcl2-routing.xlsx")
