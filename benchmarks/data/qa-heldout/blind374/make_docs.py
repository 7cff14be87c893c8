"""Generate the Word and Excel documents of the blind374 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dlm5-work-instruction.docx (python-docx: heading, a note, numbered list paragraphs, no times)
and docs/ush2-routing.xlsx (openpyxl: a title row, then a routing table with op codes 10-80, times in
minutes as numbers, a "Preceding ops" column). The Markdown table (sah7) and the numbered plain-text
instruction (mdl3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DLM5_PARAS = [
    "Mount latch housing: clamp the latch housing in the latch fixture, bolt channel up. "
    "Tool: latch fixture. Part: 1 latch housing p11592 (base).",
    "Insert latch bolt: slide the latch bolt into the bolt channel, bevel towards the door. "
    "Tool: bolt inserter. Part: 1 latch bolt p11593. After: 1.",
    "Fit bolt spring: set the compression spring behind the latch bolt. "
    "Tool: spring hook. Part: 1 compression spring p11594. After: 2.",
    "Install microswitch: clip the door microswitch onto its two pegs in the housing. "
    "Tool: ESD tweezers. Part: 1 door microswitch p11595. After: 1.",
    "Snap housing cover: close the housing with the cover until both snap hooks engage. "
    "Tool: latch fixture. Part: 1 housing cover p11596. After: 3, 4.",
    "Drive cover screws: secure the cover with two screws. "
    "Tool: torque screwdriver. Part: 2 self-tapping screws p11586. After: 5.",
    "Switch test: actuate the bolt and check that the microswitch closes and opens. "
    "Tool: continuity tester. After: 6.",
]

USH2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Load hub body", "Put the upper hub body into the hub fixture.", "hub fixture",
     "1 upper hub body p11587 (base)", 0.25, None),
    (20, "Press bearing bushing", "Press the bearing bushing into the hub body bore.", "arbor press",
     "1 bearing bushing p11581", 0.5, "10"),
    (30, "Insert feed tube", "Push the feed tube into the water inlet of the hub body.", "tube inserter",
     "1 feed tube p11588", 0.75, "10"),
    (40, "Fit O-rings", "Roll the two O-rings over the cone into the feed tube grooves.", "O-ring cone",
     "2 O-rings p11589", 0.5, "30"),
    (50, "Mount bayonet ring", "Turn the bayonet ring onto the hub body until it locks.", "bayonet wrench",
     "1 bayonet ring p11590", 1, "20; 40"),
    (60, "Fasten hub cover", "Place the hub cover and drive in both screws.", "torque screwdriver",
     "1 hub cover p11591; 2 self-tapping screws p11586", 1.25, "50"),
    (70, "Flow check", "Run water through the hub and compare the flow with the limit card.", "flow test rig",
     None, 1.5, "60"),
    (80, "Visual inspection", "Check the cover seam and the bayonet lock under the inspection lamp.",
     "inspection lamp", None, 0.5, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Door latch module DLM5 — work instruction", level=1)
    doc.add_paragraph("Note: check the microswitch lot against the traveller before starting.")
    for text in DLM5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind374"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "USH2"
    ws["A1"] = "Upper spray arm hub USH2 — assembly routing"
    for r, row in enumerate(USH2_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 44, 11, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dlm5-work-instruction.docx")
    make_xlsx(DOCS / "ush2-routing.xlsx")
