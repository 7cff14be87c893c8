"""Generate the Excel and Word documents of the blind700 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/drc6-routing.xlsx (openpyxl: sheet "DRC6", title in A1, a free-text line in A2, the routing
table from row 4 with op codes 10-80, "Std. time (s)" and "Preceding ops", numbers as numbers) and
docs/bis5-work-instruction.docx (python-docx: heading, a Note paragraph, List Number paragraphs with
Tool/Part/After fields and no times).
The Markdown table (bic3) and the prose text (drp4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DRC6_HEADER = ("Op no.", "Task", "Work content", "Equipment", "Material", "Std. time (s)", "Preceding ops")
DRC6_ROWS = [
    (10, "Clamp coupler body", "Clamp the coupler body in the soft vise jaws, threaded end up.", "bench vise",
     "1 coupler body p17027 (base)", 15, ""),
    (20, "Chase set screw threads", "Run the tap through both set screw holes to clear the threads.", "tap wrench",
     "", 35, "10"),
    (30, "Drive set screws", "Thread the two set screws into the holes until they sit flush.", "torque driver",
     "2 M6 set screws p17021", 25, "20"),
    (40, "Insert clevis pin", "Drive the clevis pin through the cross bore of the coupler.", "pin punch",
     "1 clevis pin p17028", 30, "10"),
    (50, "Fit hairpin clip", "Push the hairpin clip through the hole in the end of the clevis pin.", "clip pliers",
     "1 hairpin clip p17029", 20, "40"),
    (60, "Thread downrod", "Screw the downrod pipe into the coupler until it bottoms.", "strap wrench",
     "1 downrod pipe p17030", 45, "30; 50"),
    (70, "Check thread engagement", "Check the thread engagement with the go/no-go thread gauge.", "thread gauge",
     "", 40, "60"),
    (80, "Attach safety cable", "Loop the safety cable through the coupler and crimp the ferrule.", "crimping tool",
     "1 safety cable p17031", 50, "70"),
]

BIS5_PARAS = [
    "Clamp iron blank: clamp the stamped iron blank in the forming fixture, pad side up. Tool: forming fixture. "
    "Part: 1 stamped iron blank p17032 (base).",
    "Fit grommets: push the three rubber grommets into the blade holes of the blank. Tool: grommet pliers. "
    "Part: 3 rubber grommets p17020. After: 1.",
    "Rivet reinforcing plate: rivet the reinforcing plate to the iron arm with four blind rivets. Tool: rivet gun. "
    "Part: 1 reinforcing plate p17033, 4 blind rivets p17034. After: 1.",
    "Place blade spacers: set a blade spacer over each outer grommet. Tool: spacer jig. "
    "Part: 2 blade spacers p17035. After: 2.",
    "Mount iron on motor: set the iron on the motor flange and drive the two flange screws. Tool: torque driver. "
    "Part: 2 flange screws p17026. After: 3, 4.",
    "Touch up paint: cover any scratches on the iron with touch-up paint. Tool: paint pen. "
    "Part: 1 touch-up paint p17036. After: 5.",
    "Straightness check: lay the iron on the surface plate and check the arm for twist. Tool: surface plate. "
    "After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "DRC6"
    ws["A1"] = "Routing sheet — threaded downrod coupler DRC6"
    ws["A2"] = "Coupler for 1/2-inch downrods, line 3."
    ws.append([])
    ws.append(list(DRC6_HEADER))
    for row in DRC6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (8, 24, 62, 16, 28, 12, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stamped steel blade iron BIS5 — work instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the stamped blanks.")
    for text in BIS5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind700"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "drc6-routing.xlsx")
    make_docx(DOCS / "bis5-work-instruction.docx")
