"""Generate the Word and Excel documents of the blind349 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/scp62-routing.xlsx (openpyxl: a title row, op codes 10-70, times in seconds as numbers,
predecessors by op code) and docs/fbc15-assembly.docx (python-docx: heading and numbered paragraphs,
no times and no predecessors, so the steps follow document order).
The Markdown table (FBK38) and the numbered plain-text instruction (SCX9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCP62_ROWS = [
    (10, "Seat clip post", "Place the clip post in the riveting nest, slot facing up", "riveting nest",
     "1 clip post p11169 (base)", 12, None),
    (20, "Rivet spring leaf", "Set the spring steel leaf on the post head and close the rivet", "rivet press",
     "1 spring leaf p11170; 1 rivet p11171", 28, "10"),
    (30, "Bend leaf tip", "Bend the free end of the leaf to the clamping angle in the gauge", "bending gauge",
     "", 18, "20"),
    (40, "Thread thumb screw", "Turn the knurled thumb screw into the side of the post", "torque driver",
     "1 thumb screw p11172", 22, "10"),
    (50, "Fit rubber tip", "Push the rubber tip over the bent end of the leaf", "assembly tweezers",
     "1 rubber tip p11173", 15, "30"),
    (60, "Check clamp force", "Measure the clamping force at the leaf tip against the limit", "force gauge",
     "", 35, "40; 50"),
    (70, "Pack clip", "Put the clip in its bag and stick the lot label on the bag", "label printer",
     "1 lot label p11174", 20, "60"),
]

FBC15_PARAS = [
    "Mount focus bracket: clamp the focus bracket in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 focus bracket p11175 (base).",
    "Press pinion bushing: press the pinion bushing into the bracket bore. Tool: arbor press. "
    "Part: 1 pinion bushing p11176.",
    "Grease rack teeth: brush focus grease along the rack teeth of the bracket. Tool: grease dispenser. "
    "Part: 1 focus grease p11163.",
    "Insert pinion shaft: slide the pinion shaft through the bushing until it meshes with the rack. "
    "Tool: alignment pin. Part: 1 pinion shaft p11177.",
    "Screw stop plate: fit the stop plate under the rack and drive in the two screws. Tool: hex key. "
    "Part: 1 stop plate p11178, 2 M2 screws p11166.",
    "Press focus knob: press the focus knob onto the outer end of the pinion shaft. Tool: arbor press. "
    "Part: 1 focus knob p11168.",
    "Apply lot label: stick the lot label on the side of the bracket. Tool: label printer. "
    "Part: 1 lot label p11174.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: spring stage clip SCP62"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in SCP62_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 22, 64, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rack-and-pinion focus block FBC15 — assembly instruction", level=1)
    for text in FBC15_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind349"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scp62-routing.xlsx")
    make_docx(DOCS / "fbc15-assembly.docx")
