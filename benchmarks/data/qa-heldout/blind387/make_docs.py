"""Generate the Word and Excel documents of the blind387 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mbd2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/ctr6-routing.xlsx (openpyxl, title row and a step table with op codes 10-70, times in minutes).
The Markdown table (mbk5) and the numbered plain-text document (cts8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MBD2_PARAS = [
    "Mount bracket body: clamp the bracket body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 bracket body p11812 (base).",
    "Press drive adapter: press the drive adapter into the bracket hub. Tool: arbor press. "
    "Part: 1 drive adapter p11813. After: 1.",
    "Fit damping ring: stretch the rubber damping ring over the hub collar. Tool: ring pliers. "
    "Part: 1 damping ring p11814. After: 1.",
    "Fix motor head plate: set the motor head plate on the hub and tighten the four M5 screws. Tool: torque driver. "
    "Part: 1 motor head plate p11815, 4 M5 screws p11803. After: 2, 3.",
    "Route motor cable: lay the motor cable in the cable channel and clip it down. Tool: cable hook. After: 4.",
    "Attach end cap: snap the end cap onto the open end of the bracket body. Tool: assembly pliers. "
    "Part: 1 end cap p11816. After: 4.",
    "Final inspection: turn the drive adapter by hand and check the head plate screws with the torque driver. "
    "Tool: torque driver. After: 5, 6.",
]

CTR6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Load base plate", "Place the tensioner base plate in the ratchet fixture", "ratchet fixture",
     "1 base plate p11817 (base)", 0.5, None),
    (20, "Press pivot pin", "Press the pivot pin through the base plate", "arbor press",
     "1 pivot pin p11818", 1, "10"),
    (30, "Fit ratchet pawl", "Set the ratchet pawl on the pivot pin", "ratchet fixture",
     "1 ratchet pawl p11819", 0.75, "20"),
    (40, "Hook tension spring", "Hook the tension spring between the pawl and the base plate", "spring hook",
     "1 tension spring p11807", 0.5, "30"),
    (50, "Mount chain guides", "Clip both chain guides onto the edges of the base plate", "assembly pliers",
     "2 chain guides p11809", 1.25, "10"),
    (60, "Fix guide screws", "Drive one self-tapping screw through each chain guide", "torque driver",
     "2 self-tapping screws p11811", 1, "50"),
    (70, "Check ratchet action", "Pull a chain through the guides with the chain gauge and check that the pawl locks",
     "chain gauge", None, 1.5, "40; 60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tubular motor bracket MBD2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the motor cable away from the press.")
    for text in MBD2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind387"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Ratchet chain tensioner CTR6"
    for r, row in enumerate(CTR6_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 30, 16, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind387"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mbd2-assembly.docx")
    make_xlsx(DOCS / "ctr6-routing.xlsx")
