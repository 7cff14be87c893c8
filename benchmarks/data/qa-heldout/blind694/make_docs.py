"""Generate the Word and Excel documents of the blind694 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tib8-assembly.docx (python-docx: a heading, a note and Word-numbered paragraphs,
no times, no predecessors: the steps follow document order) and docs/cib6-routing.xlsx
(openpyxl: a title row, then a step table with times in seconds and an After column).
The Markdown routing (fib3) and the numbered text instruction (ghs5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TIB8_PARAS = [
    "Mount tape bracket: set the tape bracket body in the bracket fixture with the nose pointing out. "
    "Tool: bracket fixture. Part: 1 tape bracket body p16935 (base).",
    "Screw in insulator post: screw the ceramic insulator post into the bracket nose by hand, then snug it. "
    "Tool: socket wrench. Part: 1 insulator post p16936.",
    "Fit tape clamp: set the tape clamp jaw over the head of the post. Tool: clip pliers. "
    "Part: 1 tape clamp jaw p16937.",
    "Drive wing screw: drive the wing screw with its two spring washers through the jaw into the post. "
    "Tool: nut runner. Part: 1 wing screw p16938, 2 spring washers p16939.",
    "Insulation check: test between the clamp jaw and the bracket body at 10 kV. Tool: hipot tester.",
    "Pack bracket: bag the bracket together with four wood screws and seal the bag. Tool: bag sealer. "
    "Part: 4 wood screws p16927.",
]

CIB6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Clamp corner bracket", "Clamp the corner bracket in the bracket fixture.", "bracket fixture",
     "1 corner bracket p16928 (base)", 25, None),
    (2, "Press insulator bushings", "Press an insulator bushing into each of the two wire eyes.", "arbor press",
     "2 insulator bushings p16921", 50, "1"),
    (3, "Fit ring insulator", "Spread the ring insulator and clip it round both bushings.", "ring spreader",
     "1 ring insulator p16929", 40, "2"),
    (4, "Bolt post plate", "Bolt the bracket to its post plate with two bolts and nuts.", "torque wrench",
     "2 M6 hex bolts p16923; 2 M6 nyloc nuts p16924", 70, "1"),
    (5, "High-voltage test", "Test at 10 kV between the ring insulator and the bracket.", "hipot tester",
     "", 120, "3; 4"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tape insulator bracket TIB8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses when handling the ceramic post.")
    for text in TIB8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind694"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "CIB6"
    ws.append(["Corner insulator bracket CIB6 — routing"])
    ws.append([])
    for row in CIB6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tib8-assembly.docx")
    make_xlsx(DOCS / "cib6-routing.xlsx")
