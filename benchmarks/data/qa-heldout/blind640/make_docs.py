"""Generate the Word and Excel documents of the blind640 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pub6-assembly.docx (python-docx: heading, a revision line, numbered List Number paragraphs
with After:, no times) and docs/rfh6-routing.xlsx (openpyxl: a title row above a step table with op
codes 10-60, times in minutes as numbers, After naming op codes).
The Markdown table (fsc5) and the prose text (sfh2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PUB6_PARAS = [
    "Clamp base casting: clamp the base casting in the deck fixture with the post bores up. "
    "Tool: deck fixture. Part: 1 base casting p16027 (base).",
    "Press guide bushings: press the two guide bushings into the post bores. Tool: arbor press. "
    "Part: 2 guide bushings p16028. After: 1.",
    "Drop lift springs: drop one lift spring into each spring pocket beside the bores. Tool: spring hook. "
    "Part: 2 lift springs p16029. After: 1.",
    "Insert cleat top: push the two posts of the cleat top through the bushings and the springs. "
    "Tool: alignment mandrel. Part: 1 cleat top p16030. After: 2, 3.",
    "Fit retaining clips: snap a retaining clip into the groove of each post under the base. "
    "Tool: circlip pliers. Part: 2 retaining clips p16031. After: 4.",
    "Seal base flange: run a bead of marine sealant around the underside of the base flange. "
    "Tool: sealant gun. Part: 1 marine sealant p16036. After: 5.",
    "Pull test: pull the cleat top up to its stop and let it drop back; it must sit flush on the base. "
    "Tool: spring balance. After: 6.",
]

RFH6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (10, "Load clamp body", "Put the lower clamp body in the clamp nest, jaw up.", "clamp nest",
     "1 rail clamp body p16032 (base)", 0.5, None),
    (20, "Fit rubber liner", "Press the rubber liner into the clamp jaw and roll it in.", "hand roller",
     "1 rubber liner p16033", 1, "10"),
    (30, "Place hook arm", "Set the fender hook arm on the clamp boss with its eye over the bore.",
     "alignment mandrel", "1 hook arm p16034", 0.5, "10"),
    (40, "Press pivot bushing", "Press the pivot bushing through the arm eye and the boss.", "bushing press",
     "1 pivot bushing p16035", 1.5, "30"),
    (50, "Drive clamp screws", "Close the clamp on the test rail and drive in the four countersunk screws.",
     "torque driver", "4 M6 countersunk screws p16025", 2, "20; 40"),
    (60, "Load test", "Hang the test weight on the hook; the clamp must not slip on the rail.", "test weight",
     None, 1, "50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pull-up cleat base PUB6 — assembly instruction", level=1)
    doc.add_paragraph("Revision: B")
    for text in PUB6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind640"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Rail fender hook mount RFH6 - routing sheet"])
    ws.append([])
    for row in RFH6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 34, 11, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "pub6-assembly.docx")
    make_xlsx(DOCS / "rfh6-routing.xlsx")
