"""Generate the Word document of the blind189 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tbj8-assembly.docx (python-docx, a heading and numbered paragraphs, no times, no
predecessors: the steps follow document order) and docs/qra5-routing.xlsx (openpyxl, a merged
title row above a routing table with op codes 10-70, times in seconds as numbers, preceding ops
naming codes). The Markdown table (hct4) and the numbered plain-text instruction (scl3) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBJ8_PARAS = [
    "Clamp tow bar tube: clamp the tow bar tube in the bar vise. Tool: bar vise. "
    "Part: 1 tow bar tube p6980 (base).",
    "Press joint bushing: press the rubber joint bushing into the tube eye. Tool: arbor press. "
    "Part: 1 joint bushing p6981.",
    "Insert swivel pin: set the joint fork over the eye and push the swivel pin through fork and bushing. "
    "Tool: pin punch. Part: 1 swivel pin p6982, 1 joint fork p6983.",
    "Fit retaining circlips: snap the two retaining circlips into the pin grooves. Tool: circlip pliers. "
    "Part: 2 retaining circlips p6984.",
    "Tighten fork bolt: fit the fork clamp bolt with its nyloc nut and tighten it. Tool: torque wrench. "
    "Part: 1 fork clamp bolt p6985, 1 nyloc nut p6986.",
    "Grease joint: screw in the grease nipple and pump grease into the joint. Tool: grease gun. "
    "Part: 1 grease nipple p6987.",
    "Articulation check: swing the joint through its full angle and check it for play. Tool: angle gauge.",
]


QRA5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Clamp axle shaft", "Clamp the hollow axle shaft in the axle fixture.", "axle fixture",
     "1 axle shaft p6990 (base)", 15, ""),
    (20, "Press wheel bearings", "Press both sealed wheel bearings onto the shaft.", "arbor press",
     "2 wheel bearings p6991", 50, "10"),
    (30, "Insert release button", "Insert the release button and its spring into the shaft end.", "assembly tweezers",
     "1 release button p6992; 1 button spring p6993", 25, "10"),
    (40, "Fit locking balls", "Drop the three locking balls into the cross holes of the shaft.", "ball feeder",
     "3 locking balls p6994", 35, "30"),
    (50, "Fit retaining circlips", "Snap the circlips into the grooves next to the bearings.", "circlip pliers",
     "2 retaining circlips p6984", 30, "20; 40"),
    (60, "Press dust cap", "Press the dust cap over the button end.", "arbor press",
     "1 dust cap p6995", 20, "50"),
    (70, "Release force check", "Push the button and measure the force that frees the locking balls.", "force gauge",
     "", 45, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Quick-release wheel axle QRA5 (bicycle trailer, rev. A)"
    ws.merge_cells("A1:G1")
    for r, row in enumerate(QRA5_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value != "":
                ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tow bar joint TBJ8 — assembly instruction", level=1)
    doc.add_paragraph("Note: the tow bar tube is powder-coated; do not scratch it in the vise.")
    for text in TBJ8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind189"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tbj8-assembly.docx")
    make_xlsx(DOCS / "qra5-routing.xlsx")
