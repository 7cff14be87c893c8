"""Generate the Word and Excel documents of the blind105 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/avl5-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/hrg3-routing.xlsx (openpyxl, one sheet with a routing table, times in seconds).
The Markdown table (gbl7) and the numbered text (agh2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AVL5_PARAS = [
    "Load vent housing: place the vent housing in the vent fixture, air side down. Tool: vent fixture. "
    "Part: 1 vent housing p9421 (base).",
    "Insert louvre blades: drop the five louvre blades into their bearing holes. Tool: blade jig. "
    "Part: 5 louvre blades p9422. After: 1.",
    "Fit link bar: clip the link bar onto the pins of all blades. Tool: clip press. "
    "Part: 1 link bar p9423. After: 2.",
    "Mount thumbwheel: clip the thumbwheel onto its axle in the housing side. Tool: clip press. "
    "Part: 1 thumbwheel p9424. After: 1.",
    "Fit shut-off flap: set the shut-off flap in the rear duct with its two bushings. Tool: flap pliers. "
    "Part: 1 shut-off flap p9425, 2 flap bushings p9426. After: 4.",
    "Install bezel: snap the bezel over the front and drive in the two M4 screws. Tool: torque driver. "
    "Part: 1 bezel p9427, 2 M4 screws p9410. After: 3, 5.",
    "Airflow check: blow air through the vent and check the blades swing and the flap closes. "
    "Tool: airflow tester. After: 6.",
]

HRG3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load sleeve body", "Put the guide sleeve body in the sleeve nest.", "sleeve nest",
     "1 guide sleeve body p9411 (base)", 15, ""),
    (20, "Insert locking spring", "Push the locking spring into the side slot of the sleeve.", "spring pliers",
     "1 locking spring p9412", 30, "10"),
    (30, "Snap release button", "Snap the release button over the locking spring.", "clip press",
     "1 release button p9413", 20, "20"),
    (40, "Press bushing", "Press the PTFE bushing into the sleeve bore.", "bushing press",
     "1 PTFE bushing p9414", 25, "10"),
    (50, "Screw detent plate", "Fit the detent plate and drive in both M4 screws.", "torque driver",
     "1 detent plate p9415; 2 M4 screws p9410", 40, "30; 40"),
    (60, "Fit trim cap", "Clip the trim cap on the sleeve collar.", "clip press",
     "1 trim cap p9416", 15, "50"),
    (70, "Apply part label", "Print the part label and stick it under the collar.", "label printer",
     "1 part label p9417", 10, "60"),
    (80, "Push-out force test", "Insert a test rod and measure the force to push it out past the detent.",
     "force gauge", "", 45, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Air vent louvre AVL5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the blades by their edges only; the chrome finish marks easily.")
    for text in AVL5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind105"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Headrest guide sleeve HRG3 - routing sheet"])
    ws.append([])
    for row in HRG3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "avl5-assembly.docx")
    make_xlsx(DOCS / "hrg3-routing.xlsx")
