"""Generate the Word and Excel documents of the blind320 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pca8-routing.xlsx (openpyxl, a title row and a step table with op codes 10-80, times in
seconds, a Preceding ops column) and docs/sph5-assembly.docx (python-docx, heading, a Note line and
Word-numbered paragraphs with Tool / Part / After, no times).
The Markdown table (loh3) and the numbered plain-text instruction (tca2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PCA8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load main arm", "Place the main arm in the arm nest, pivot bore up.", "arm nest",
     "1 main arm p10687 (base)", 15, ""),
    (20, "Press arm bushing", "Press the arm bushing into the pivot bore.", "arbor press",
     "1 arm bushing p10688", 35, "10"),
    (30, "Fit shoe bracket", "Clip the shoe bracket onto the far end of the main arm.", "bracket jig",
     "1 shoe bracket p10689", 40, "10"),
    (40, "Rivet forearm", "Rivet the forearm to the main arm elbow with two rivets.", "riveting machine",
     "1 forearm p10690; 2 rivets p10691", 55, "20"),
    (50, "Mount slide shoe", "Push the slide shoe onto the shoe bracket pin.", "bracket jig",
     "1 slide shoe p10692", 30, "30"),
    (60, "Tighten pivot screw", "Put the thrust washer on and tighten the pivot screw to 12 Nm.", "torque driver",
     "1 pivot screw p10693; 1 thrust washer p10682", 25, "40; 50"),
    (70, "Apply label", "Print the arm label and stick it on the main arm.", "label printer",
     "1 arm label p10694", 10, "60"),
    (80, "Stroke check", "Move the arm through its full stroke and check it against the gauge.", "stroke gauge",
     "", 45, "70"),
]

SPH5_PARAS = [
    "Clamp hinge leaf: clamp the spring hinge leaf in the hinge fixture. Tool: hinge fixture. "
    "Part: 1 spring hinge leaf p10695 (base).",
    "Insert torsion spring: slide the torsion spring into the barrel. Tool: spring winder. "
    "Part: 1 torsion spring p10696. After: 1.",
    "Press bushings: press the two nylon bushings into the barrel ends. Tool: arbor press. "
    "Part: 2 nylon bushings p10681. After: 1.",
    "Insert hinge pin: drive the hinge pin through the barrel and the spring. Tool: pin punch. "
    "Part: 1 hinge pin p10684. After: 2, 3.",
    "Wind spring: turn the tension adjuster four clicks and lock it with the tension pin. Tool: spring winder. "
    "Part: 1 tension pin p10697. After: 4.",
    "Fit end caps: press the two end caps onto the barrel. Tool: arbor press. "
    "Part: 2 end caps p10685. After: 5.",
    "Closing force check: measure the closing force at the leaf edge. Tool: force gauge. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PCA8"
    ws.append(["Routing sheet: parallel closer arm PCA8"])
    ws.append([])
    for row in PCA8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Spring hinge SPH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the torsion spring.")
    for text in SPH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind320"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pca8-routing.xlsx")
    make_docx(DOCS / "sph5-assembly.docx")
