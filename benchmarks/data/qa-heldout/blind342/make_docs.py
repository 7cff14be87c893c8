"""Generate the Word and Excel documents of the blind342 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hgs2-assembly.docx (python-docx: heading, a note, numbered paragraphs, no times, no
predecessors, so the steps follow document order) and docs/rgx2-routing.xlsx (openpyxl: a title
row, an empty row, then a routing table with op codes 10-80, times in seconds and a Predecessors
column). The Markdown table (drg7) and the numbered plain text (hrx9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HGS2_PARAS = [
    "Mount socket body: clamp the plastic socket body in the holding fixture with the collar facing up. "
    "Tool: holding fixture. Part: 1 socket body p11053 (base).",
    "Press guide bushing: press the guide bushing into the socket bore until it sits flush with the collar. "
    "Tool: arbor press. Part: 1 guide bushing p11054.",
    "Insert locking slider: slide the locking slider into the side slot of the socket body. "
    "Tool: slider gauge. Part: 1 locking slider p11055.",
    "Fit slider spring: hook the slider spring between the slider and the spring post. "
    "Tool: spring hook. Part: 1 slider spring p11056.",
    "Snap push button: snap the push button onto the end of the locking slider. "
    "Tool: button anvil. Part: 1 push button p11057.",
    "Notch engagement check: run the test post down the bushing and check that the slider catches in every notch. "
    "Tool: test post gauge.",
]

RGX2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load cartridge housing", "Place the cartridge housing in the housing fixture", "housing fixture",
     "1 cartridge housing p11046 (base)", 18, ""),
    (20, "Grease pinion bore", "Dose gear grease into the pinion bore of the housing", "grease dispenser",
     "1 gear grease p11041", 12, "10"),
    (30, "Press drive pinion", "Press the drive pinion into the greased bore", "pinion press",
     "1 drive pinion p11047", 25, "20"),
    (40, "Fit return spring", "Hook the return spring onto its two posts in the housing", "spring hook",
     "1 return spring p11048", 30, "10"),
    (50, "Mount sector gear", "Set the sector gear on its pivot so it meshes with the pinion", "gear alignment pin",
     "1 sector gear p11049", 35, "30; 40"),
    (60, "Screw cover plate", "Fit the cover plate and drive in the three screws", "torque driver",
     "1 cover plate p11050; 3 M5 screws p11051", 45, "50"),
    (70, "Release torque test", "Cycle the release lever and record the release torque", "torque test stand",
     "", 60, "60"),
    (80, "Apply traceability label", "Print the traceability label and stick it on the cover plate", "label printer",
     "1 traceability label p11052", 10, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Headrest guide socket HGS2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the socket body for flash on the collar before you start.")
    for text in HGS2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind342"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Recliner gear cartridge RGX2 - routing sheet"])
    ws.append([])
    for row in RGX2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hgs2-assembly.docx")
    make_xlsx(DOCS / "rgx2-routing.xlsx")
