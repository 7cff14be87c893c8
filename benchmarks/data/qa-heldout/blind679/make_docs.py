"""Generate the Word and Excel documents of the blind679 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/kbs3-assembly.docx (python-docx: heading, a note paragraph, List Number paragraphs,
no times) and docs/krk5-routing.xlsx (openpyxl: title and note rows, op codes 10-70, times in minutes).
The Markdown table (tkb4) and the prose text (bwb6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KBS3_PARAS = [
    "Mount baseplate unit: set the kingpin baseplate unit on the stack fixture with the kingpin up. "
    "Tool: stack fixture. Part: 1 kingpin baseplate unit p16670 (base).",
    "Seat bottom washer: drop the cupped washer over the kingpin, cup side up. Tool: washer placer. "
    "Part: 1 cupped washer p16663. After: 1.",
    "Fit bottom bushing: push the barrel bushing over the kingpin onto the washer. Tool: bushing pusher. "
    "Part: 1 barrel bushing p16664. After: 2.",
    "Grease hanger pivot: brush grease on the pivot pin of the hanger. Tool: grease brush. "
    "Part: 1 pivot grease p16671. After: 1.",
    "Set hanger: lower the truck hanger over the kingpin so the pivot pin goes into the pivot cup. "
    "Tool: stack fixture. Part: 1 truck hanger p16672. After: 3, 4.",
    "Fit top bushing: push the cone bushing over the kingpin onto the hanger. Tool: bushing pusher. "
    "Part: 1 cone bushing p16673. After: 5.",
    "Seat top washer: put the cupped washer on the top bushing, cup side down. Tool: washer placer. "
    "Part: 1 cupped washer p16663. After: 6.",
    "Tighten kingpin nut: screw the kingpin nut onto the kingpin and tighten it. Tool: torque wrench. "
    "Part: 1 kingpin nut p16665. After: 7.",
    "Check lean: tilt the hanger to both sides and check that it comes back to centre. Tool: lean tester. "
    "After: 8.",
]

KRK5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Place kit tray", "Put an empty kit tray on the packing table.", "packing table",
     "1 kit tray p16674 (base)", 0.25, ""),
    (20, "Gauge kingpin threads", "Run the thread ring gauge over the thread of each kingpin bolt.",
     "thread ring gauge", "2 kingpin bolts p16661", 1, "10"),
    (30, "Count washers", "Count the cupped washers into the tray on the scale.", "counting scale",
     "4 cupped washers p16663", 0.5, "10"),
    (40, "Check bushings", "Check the hardness of each barrel bushing and put it in the tray.", "durometer",
     "4 barrel bushings p16664", 1.5, "10"),
    (50, "Start kingpin nuts", "Run a kingpin nut two turns onto each gauged kingpin bolt.", "nut starter",
     "2 kingpin nuts p16665", 0.5, "20"),
    (60, "Seal kit bag", "Slide the full tray into the poly bag and heat-seal the bag.", "bag sealer",
     "1 poly bag p16675", 0.75, "30; 40; 50"),
    (70, "Label kit", "Print the kit label and stick it on the sealed bag.", "label printer",
     "1 kit label p16676", 0.5, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Kingpin bushing stack KBS3 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only bushings from the same durometer batch.")
    for text in KBS3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind679"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing: kingpin retrofit kit KRK5"
    ws["A2"] = "Packing line 1, one kit per tray."
    for r, row in enumerate(KRK5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "kbs3-assembly.docx")
    make_xlsx(DOCS / "krk5-routing.xlsx")
