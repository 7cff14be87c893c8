"""Generate the Word and Excel documents of the blind213 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tfl7-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/dpa9-routing.xlsx (openpyxl, a title row and a step table with op codes, times in seconds).
The Markdown table (bgb4) and the numbered plain text (mgh2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TFL7_PARAS = [
    "Seat lock body: place the lock body in the assembly fixture, slot facing up. Tool: assembly fixture. "
    "Part: 1 lock body p9393 (base).",
    "Insert T-bolt: slide the T-bolt up through the body slot. Tool: bolt guide. "
    "Part: 1 T-bolt p9394. After: 1.",
    "Press cam bushing: press the cam bushing into the side bore of the body. Tool: arbor press. "
    "Part: 1 cam bushing p9395. After: 1.",
    "Mount cam lever: set the cam lever over the bushing and drive the roll pin through both. Tool: pin punch. "
    "Part: 1 cam lever p9396, 1 roll pin p9397. After: 2, 3.",
    "Screw on thumb knob: thread the knurled thumb knob onto the T-bolt. Tool: torque driver. "
    "Part: 1 knurled thumb knob p9381. After: 4.",
    "Function check: lock and release the lever on a test track and check the clamping force. Tool: test track. "
    "After: 5.",
]

DPA9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load adapter housing", "Put the moulded adapter housing in the housing nest.", "housing nest",
     "1 adapter housing p9387 (base)", 12, ""),
    (20, "Press magnet ring", "Press the magnet ring into the housing collar.", "arbor press",
     "1 magnet ring p9388", 35, "10"),
    (30, "Glue foam gasket", "Glue the foam gasket around the inside of the collar.", "glue gun",
     "1 foam gasket p9389", 50, "20"),
    (40, "Fit hose cuff", "Stretch the rubber hose cuff over the housing outlet.", "cuff expander",
     "1 hose cuff p9390", 25, "10"),
    (50, "Attach blast gate", "Screw the blast gate slide to the housing flange.", "hex key",
     "1 blast gate slide p9391; 2 M6 socket cap screws p9380", 40, "30; 40"),
    (60, "Fit hose clamp", "Put the worm-drive hose clamp over the cuff and snug it.", "clamp pliers",
     "1 worm-drive hose clamp p9392", 20, "50"),
    (70, "Suction test", "Connect the adapter to the extractor and measure the air speed at the port.", "anemometer",
     "", 60, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("T-track fence lock TFL7 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the cam surfaces free of grease.")
    for text in TFL7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind213"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: dust port adapter DPA9"])
    ws.append([])
    for row in DPA9_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind213"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tfl7-assembly.docx")
    make_xlsx(DOCS / "dpa9-routing.xlsx")
