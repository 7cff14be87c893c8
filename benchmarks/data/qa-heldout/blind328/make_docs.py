"""Generate the Word and Excel documents of the blind328 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbl7-assembly.docx (python-docx: heading, a note line and numbered paragraphs; no times, no
predecessors, so the steps follow document order) and docs/ebc6-routing.xlsx (openpyxl: a title row above
an op-coded step table, times in seconds, predecessors by op code).
The Markdown table (sbc4) and the numbered plain-text instruction (hsl9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBL7_PARAS = [
    "Place lock collar: set the lock collar in the assembly fixture, bayonet lugs facing up. "
    "Tool: assembly fixture. Part: 1 lock collar p10832 (base).",
    "Insert locking pins: press the two locking pins into the collar holes. Tool: pin press. "
    "Part: 2 locking pins p10833.",
    "Grease bayonet track: apply a thin film of food-grade grease to the bayonet track. Tool: grease dispenser.",
    "Fit detent spring: hook the detent spring into its pocket next to the release slot. Tool: spring hook. "
    "Part: 1 detent spring p10834.",
    "Snap release button: snap the release button over the detent spring. Tool: snap fixture. "
    "Part: 1 release button p10835.",
    "Press safety magnet: press the safety magnet into the collar tab that trips the hopper switch. "
    "Tool: pin press. Part: 1 safety magnet p10836.",
    "Twist test: lock and unlock the collar on the test hopper ten times and check that it clicks home. "
    "Tool: test hopper.",
]

EBC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load carrier plate", "Put the carrier plate in the nest, burr seat facing up", "carrier nest",
     "1 carrier plate p10827 (base)", 20, ""),
    (20, "Press needle bearing", "Press the needle bearing into the plate hub", "arbor press",
     "1 needle bearing p10828", 35, "10"),
    (30, "Fit worm gear", "Slide the worm gear onto the hub and engage it with the adjuster", "gear mounting tool",
     "1 worm gear p10829", 50, "20"),
    (40, "Insert lower burr", "Lay the flat burr in its seat and align it on the burr jig", "burr alignment jig",
     "1 flat burr p10830", 45, "10"),
    (50, "Fasten lower burr", "Drive the three burr screws in crosswise", "torque driver",
     "3 M3 screws p10825", 30, "40"),
    (60, "Attach micrometer knob", "Push the micrometer knob onto the worm shaft and tighten the grub screw",
     "hex key", "1 micrometer knob p10831", 40, "30; 50"),
    (70, "Set zero point", "Turn the knob until the burrs touch and set the scale to zero", "feeler gauge",
     "", 15, "60"),
    (80, "Spin test", "Run the carrier on the test motor for one minute and listen for burr contact",
     "test motor stand", "", 60, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hopper bayonet lock HBL7 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the grease away from the magnet pocket.")
    for text in HBL7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind328"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: espresso burr carrier EBC6"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(EBC6_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 30, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hbl7-assembly.docx")
    make_xlsx(DOCS / "ebc6-routing.xlsx")
