"""Generate the Word and Excel documents of the blind555 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/plk29-assembly.docx (python-docx: heading, a Note paragraph, List Number paragraphs,
no times, no After fields, so document order) and docs/bir47-routing.xlsx (openpyxl: title in A1,
a blank row, a routing table with op codes 10-80, Time (s) and Preceding ops, numbers as numbers).
The Markdown table (tsk61) and the prose text (dbi52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PLK29_PARAS = [
    "Clamp fitter cup: set the fitter cup in the assembly fixture, open side up. Tool: assembly fixture. "
    "Part: 1 fitter cup p14614 (base).",
    "Thread pendant cord: feed the pendant cord through the fitter cup and lock it in the strain relief. "
    "Tool: cord threader. Part: 1 pendant cord p14615, 1 strain relief p14616.",
    "Strip cord ends: strip both conductor ends of the pendant cord. Tool: wire stripper.",
    "Attach socket: connect the E26 socket to the cord ends and screw it to the fitter cup. "
    "Tool: torque screwdriver. Part: 1 E26 socket p14617, 2 M4 screws p14602.",
    "Hang pendant shade: hang the opal pendant shade on the socket ring and tighten the shade ring. "
    "Tool: shade wrench. Part: 1 opal pendant shade p14618.",
    "Continuity test: check continuity and polarity from the cord ends to the socket. Tool: continuity tester.",
]

BIR47_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
BIR47_ROWS = [
    (10, "Load blade iron", "Place the cast blade iron in the riveting fixture, blade side up.", "riveting fixture",
     "1 cast blade iron p14606 (base)", 15, ""),
    (20, "Press rubber grommets", "Press the three rubber grommets into the blade mounting holes.", "grommet press",
     "3 rubber grommets p14607", 35, "10"),
    (30, "Rivet spacer plate", "Rivet the spacer plate to the iron neck.", "rivet press",
     "1 spacer plate p14608; 2 aluminium rivets p14609", 40, "10"),
    (40, "Fit balancing clip", "Clip the balancing weight onto the tip of the iron.", "clip pliers",
     "1 balancing clip p14610", 20, "20"),
    (50, "Check blade pitch", "Measure the blade pitch of the iron on the gauge plate.", "pitch gauge",
     "", 30, "30; 40"),
    (60, "Start motor screws", "Start the two motor screws with their lock washers in the iron.", "torque screwdriver",
     "2 motor screws p14611; 2 lock washers p14612", 25, "50"),
    (70, "Apply part label", "Stick the part label on the underside of the iron.", "label applicator",
     "1 part label p14613", 10, "50"),
    (80, "Final inspection", "Look over the rivets, grommets and label under the inspection lamp.", "inspection lamp",
     "", 20, "60; 70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pendant light kit PLK29 — assembly instruction", level=1)
    doc.add_paragraph("Note: disconnect the test supply before touching the socket.")
    for text in PLK29_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind555"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "BIR47"
    ws["A1"] = "Routing sheet — swept blade iron BIR47"
    ws.append([])
    ws.append(list(BIR47_HEADER))
    for row in BIR47_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "plk29-assembly.docx")
    make_xlsx(DOCS / "bir47-routing.xlsx")
