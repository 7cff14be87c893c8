"""Generate the Excel and Word documents of the blind714 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fsp3-routing.xlsx (openpyxl, a title line above a routing table with op codes, times in seconds)
and docs/grs5-assembly.docx (python-docx, heading and numbered paragraphs with After, no times).
The Markdown table (dab8) and the numbered plain-text instruction (fsa7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FSP3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place pivot housing", "Set the pivot housing in the housing nest, spindle bore up.", "housing nest",
     "1 pivot housing p17246 (base)", 20, ""),
    (20, "Press thrust bearing", "Press the thrust bearing onto the housing boss.", "bushing press",
     "1 thrust bearing p17247", 45, "10"),
    (30, "Insert pivot spindle", "Lower the pivot spindle through the thrust bearing.", "spindle guide",
     "1 pivot spindle p17248", 30, "20"),
    (40, "Press shaft seal", "Press the shaft seal into the seal groove of the housing.", "seal press",
     "1 shaft seal p17249", 25, "10"),
    (50, "Screw top cap", "Put the top cap on and drive in the four countersunk screws crosswise.", "torque screwdriver",
     "1 top cap p17250; 4 M5 countersunk screws p17245", 55, "30; 40"),
    (60, "Fill hydraulic oil", "Fill the damping chamber with the oil charge and bleed it.", "oil dispenser",
     "1 hydraulic oil charge p17251", 90, "50"),
    (70, "Leak test", "Pressurise the chamber and watch the seal for oil for two minutes.", "leak tester",
     "", 120, "60"),
]

GRS5_PARAS = [
    "Clamp slider body: clamp the slider body in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 slider body p17252 (base).",
    "Press roller axle: press the roller axle into the slider body. Tool: bushing press. "
    "Part: 1 roller axle p17253. After: 1.",
    "Fit guide roller: slide the guide roller onto the axle and snap the circlip into the groove. Tool: circlip pliers. "
    "Part: 1 guide roller p17254, 1 circlip p17255. After: 2.",
    "Insert stop buffers: push the two rubber stop buffers into the pockets at both ends. Tool: rubber mallet. "
    "Part: 2 stop buffers p17256. After: 1.",
    "Screw cover plate: fit the cover plate over the roller and drive in two countersunk screws. Tool: torque screwdriver. "
    "Part: 1 cover plate p17244, 2 M5 countersunk screws p17245. After: 3, 4.",
    "Roll check: run the slider along a test rail and check that the roller turns freely. Tool: test rail. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Floor spring pivot FSP3"
    ws["A2"] = "Routing sheet, revision A. Oil: HLP 15."
    for r, row in enumerate(FSP3_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Closer guide rail slider GRS5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the rubber buffers away from grease.")
    for text in GRS5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind714"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fsp3-routing.xlsx")
    make_docx(DOCS / "grs5-assembly.docx")
