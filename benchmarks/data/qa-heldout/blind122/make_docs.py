"""Generate the Excel and Word documents of the blind122 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crb7-routing.xlsx (openpyxl, a title row above a step table with op codes 10-80, times in
seconds) and docs/rpm6-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (cva4) and the numbered plain-text instruction (dss3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRB7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load bezel frame", "Place the bezel frame face down in the bezel nest.", "bezel nest",
     "1 bezel frame p1660 (base)", 20, ""),
    (20, "Insert light pipe", "Press the LED light pipe into the slot above the card throat.", "light pipe press",
     "1 LED light pipe p1661", 30, "10"),
    (30, "Fit card throat", "Snap the card throat insert into the slot opening.", "snap fixture",
     "1 card throat insert p1662", 25, "10"),
    (40, "Mount shutter", "Fit the anti-skimming shutter behind the throat and hook in its two springs.", "spring hook",
     "1 anti-skimming shutter p1663; 2 shutter springs p1664", 45, "30"),
    (50, "Bond antenna foil", "Peel the liner and roll the contactless antenna foil onto the back of the frame.",
     "antenna roller", "1 NFC antenna foil p1665", 35, "20"),
    (60, "Fasten back plate", "Put the back plate on and drive in the three screws.", "torque driver",
     "1 back plate p1666; 3 M2.5 screws p1657", 40, "40; 50"),
    (70, "Apply serial label", "Print the serial label and stick it on the back plate.", "label printer",
     "1 serial label p1667", 15, "60"),
    (80, "Card insertion test", "Push the test card through the throat twenty times and check the shutter opens.",
     "test card", "", 60, "70"),
]

RPM6_PARAS = [
    "Clamp printer chassis: clamp the printer chassis in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 printer chassis p1680 (base).",
    "Fit print head: lay the thermal print head on its bracket and push the flex cable into its socket. "
    "Tool: ESD tweezers. Part: 1 thermal print head p1681, 1 flex cable p1682. After: 1.",
    "Install platen roller: drop the platen roller into its bearings and close the release lever. "
    "Tool: roller gauge. Part: 1 platen roller p1683. After: 1.",
    "Mount auto-cutter: set the auto-cutter on the chassis and drive in the two screws. Tool: torque driver. "
    "Part: 1 auto-cutter p1684, 2 M2.5 screws p1657. After: 2, 3.",
    "Fit paper guide: snap the paper guide onto the feed side of the chassis. Tool: snap fixture. "
    "Part: 1 paper guide p1685. After: 4.",
    "Connect control board: plug the control board onto the chassis connector. Tool: ESD tweezers. "
    "Part: 1 control board p1686. After: 4.",
    "Print test ticket: load a paper roll and print the test ticket from the service menu. Tool: service laptop. "
    "Part: 1 paper roll p1687. After: 5, 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: card reader bezel CRB7"])
    ws.append([])
    for row in CRB7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Receipt printer module RPM6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the print head in its ESD bag until step 2.")
    for text in RPM6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind122"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "crb7-routing.xlsx")
    make_docx(DOCS / "rpm6-assembly.docx")
