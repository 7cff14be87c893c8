"""Generate the Word and Excel documents of the blind557 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dlh3-assembly.docx (python-docx: heading, a note line and numbered paragraphs, no times,
no predecessors, so the steps follow document order) and docs/slc7-routing.xlsx (openpyxl: a title
row above the header, op codes 10-80, times in seconds, a "Preceding ops" column).
The Markdown table (cdl4) and the numbered plain-text instruction (pcm9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DLH3_PARAS = [
    "Mount handle base: place the handle base in the assembly fixture with the bore facing up. "
    "Tool: assembly fixture. Part: 1 handle base p14633 (base).",
    "Insert handle shaft: press the handle shaft through the bore of the base. Tool: arbor press. "
    "Part: 1 handle shaft p14634.",
    "Fit return spring: slip the return spring over the shaft and hook its end into the base notch. "
    "Tool: spring hook. Part: 1 return spring p14635.",
    "Attach handle grip: set the handle grip on the shaft and drive in the two screws. Tool: torque driver. "
    "Part: 1 handle grip p14636, 2 M2 screws p14625.",
    "Apply lot label: print the lot label and stick it on the underside of the base. Tool: label printer. "
    "Part: 1 lot label p14632.",
    "Function check: turn the handle through its full travel and check that it springs back. Tool: torque gauge.",
]

SLC7_TITLE = "Slide clamp SLC7 — routing sheet"
SLC7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load clamp body", "Place the slide clamp body in the clamp nest.", "clamp nest",
     "1 slide clamp body p14627 (base)", 12, None),
    (20, "Insert tubing guide", "Press the tubing guide insert into the keyhole slot.", "guide press",
     "1 tubing guide insert p14628", 30, "10"),
    (30, "Deburr slot edges", "Deburr both edges of the keyhole slot.", "deburring tool", None, 45, "20"),
    (40, "Snap flow-stop tab", "Snap the flow-stop tab onto the clamp tongue.", "snap fixture",
     "1 flow-stop tab p14629", 18, "10"),
    (50, "Insert occlusion springs", "Hook the two occlusion springs into the spring pockets.", "spring hook",
     "2 occlusion springs p14630", 40, "30; 40"),
    (60, "Weld cover", "Place the clamp cover and weld it to the body.", "ultrasonic welder",
     "1 clamp cover p14631", 25, "50"),
    (70, "Apply lot label", "Print the lot label and stick it on the cover.", "label printer",
     "1 lot label p14632", 15, "60"),
    (80, "Occlusion test", "Slide a test tube segment into the slot and check for flow at 2 bar.",
     "occlusion tester", None, 50, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Door latch handle DLH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle parts are cosmetic; wear lint-free gloves.")
    for text in DLH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind557"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SLC7"
    ws.append([SLC7_TITLE])
    ws.append([])
    for row in SLC7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 60, 20, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dlh3-assembly.docx")
    make_xlsx(DOCS / "slc7-routing.xlsx")
