"""Generate the Word and Excel documents of the blind705 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/rhb3-assembly.docx (python-docx: heading, a note and numbered paragraphs with
After fields, no times) and docs/etr5-routing.xlsx (openpyxl: title rows above a step table
with op codes 10-70, times in seconds, preceding ops). The Markdown routing (bhb7) and the
prose instruction (etr8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RHB3_PARAS = [
    "Load bridge body: place the bridge body in the bridge fixture. Tool: bridge fixture. "
    "Part: 1 bridge body p17106 (base).",
    "Press hinge bushings: press the two hinge bushings into the bridge knuckles. Tool: hinge press. "
    "Part: 2 hinge bushings p17107. After: 1.",
    "Insert focus spindle: thread the focus spindle into the centre bore of the bridge. Tool: spindle wrench. "
    "Part: 1 focus spindle p17108. After: 1.",
    "Fit hinge pin: push the hinge pin through both bushings. Tool: hinge press. "
    "Part: 1 hinge pin p17109. After: 2.",
    "Fasten bridge cover: set the bridge cover on and drive in the four cover screws. Tool: torque screwdriver. "
    "Part: 1 bridge cover p17115, 4 M1.4 cap screws p17105. After: 3, 4.",
    "Check hinge friction: swing the barrels open and shut and measure the hinge torque. "
    "Tool: hinge torque gauge. After: 5.",
    "Apply serial label: stick the serial label on the underside of the bridge. Tool: label applicator. "
    "Part: 1 serial label p17116. After: 6.",
]

ETR5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load twist ring", "Place the twist ring in the ring nest, detent track up.", "ring nest",
     "1 twist ring p17110 (base)", 15, None),
    (20, "Grease detent track", "Apply a thin bead of grease along the detent track.", "grease dispenser",
     None, 25, "10"),
    (30, "Insert detent balls", "Drop the three detent balls into their pockets in the track.", "ball feeder",
     "3 detent balls p17111", 30, "20"),
    (40, "Fit rubber eyecup", "Stretch the rubber eyecup over the ring collar.", "eyecup stretcher",
     "1 rubber eyecup p17112", 45, "10"),
    (50, "Snap inner sleeve", "Push the inner sleeve into the ring until it clicks.", "snap press",
     "1 inner sleeve p17113", 20, "30; 40"),
    (60, "Fit retaining clip", "Spread the retaining clip and seat it in the sleeve groove.", "circlip pliers",
     "1 retaining clip p17114", 35, "50"),
    (70, "Twist test", "Turn the ring through all detent positions and measure the twist torque.",
     "twist torque tester", None, 40, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Roof prism hinge bridge RHB3 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the bridge body with lint-free gloves.")
    for text in RHB3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind705"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "ETR5"
    ws["A1"] = "Routing sheet: eyecup twist ring ETR5"
    ws["A2"] = "Station E2, twist ring line."
    for r, row in enumerate(ETR5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rhb3-assembly.docx")
    make_xlsx(DOCS / "etr5-routing.xlsx")
