"""Generate the Excel and Word documents of the blind631 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/icl47-routing.xlsx (openpyxl: a title row, then a step table with op codes 10-70,
times in seconds as numbers, a Preceding ops column) and docs/crl19-assembly.docx (python-docx:
a heading, a note paragraph and numbered work-instruction paragraphs with After fields, no times).
The Markdown table (ptr31) and the prose text (mfr52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ICL47_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load latch housing", "Set the latch housing in the latch nest, window facing out", "latch nest",
     "1 latch housing p15867 (base)", 15, None),
    (20, "Insert latch lever", "Drop the latch lever onto the pivot boss of the housing", "ESD tweezers",
     "1 latch lever p15868", 25, "10"),
    (30, "Press pivot pin", "Press the pivot pin through the housing and the lever", "arbor press",
     "1 pivot pin p15869", 35, "20"),
    (40, "Hook latch spring", "Hook the latch spring between the lever tail and the housing post", "spring hook",
     "1 latch spring p15870", 30, "30"),
    (50, "Fit release button", "Snap the release button into the housing window", "snap fixture",
     "1 release button p15871", 20, "10"),
    (60, "Screw cover plate", "Lay the cover plate over the lever and drive in both screws", "torque driver",
     "1 cover plate p15872; 2 M2 screws p15873", 40, "40; 50"),
    (70, "Latch function test", "Cycle the latch ten times and record the release force", "force gauge",
     None, 50, "60"),
]

CRL19_PARAS = [
    "Clamp latch frame: clamp the latch frame in the latch nest. Tool: latch nest. "
    "Part: 1 latch frame p15877 (base).",
    "Insert release slider: slide the release slider into the guide rail of the frame. Tool: ESD tweezers. "
    "Part: 1 release slider p15878. After: 1.",
    "Press latch hook: press the latch hook onto the frame pivot until it sits flush. Tool: arbor press. "
    "Part: 1 latch hook p15879. After: 1.",
    "Hook latch spring: hook the latch spring between the slider tab and the hook arm. Tool: spring hook. "
    "Part: 1 latch spring p15870. After: 2, 3.",
    "Fasten frame screws: drive the two screws into the frame bosses to close the guide rail. Tool: torque driver. "
    "Part: 2 M2 screws p15873. After: 4.",
    "Release check: push the slider through its full stroke and measure the force at which the hook lets go. "
    "Tool: force gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Ink cartridge latch ICL47 — assembly routing"])
    ws.append([])
    for row in ICL47_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cartridge release latch CRL19 — work instruction", level=1)
    doc.add_paragraph("Note: check the latch nest for burrs before each shift.")
    for text in CRL19_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind631"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "icl47-routing.xlsx")
    make_docx(DOCS / "crl19-assembly.docx")
