"""Generate the Word and Excel documents of the blind573 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mcb8-assembly.docx (python-docx, heading, a note and numbered paragraphs with After, no times) and
docs/bfr8-routing.xlsx (openpyxl, a title row and a step table, times in seconds as numbers).
The Markdown table (fcb3) and the numbered plain text (sfr2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MCB8_PARAS = [
    "Mount base casting: set the stainless base casting in the deck fixture. Tool: deck fixture. "
    "Part: 1 base casting p14908 (base).",
    "Fit backing plate: lay the backing plate under the casting on the locating pins. Tool: locating pins. "
    "Part: 1 backing plate p14909. After: 1.",
    "Screw backing plate: drive the six countersunk screws through the backing plate into the casting. "
    "Tool: torque driver. Part: 6 M5 countersunk screws p14904. After: 2.",
    "Set horn body: lower the horn body onto the casting studs. Tool: lifting clamp. "
    "Part: 1 horn body p14911. After: 1.",
    "Tighten horn bolts: tighten the three horn bolts crosswise to the specified torque. Tool: torque wrench. "
    "Part: 3 horn bolts p14912. After: 4.",
    "Apply gasket: press the neoprene gasket onto the underside of the backing plate. Tool: gasket roller. "
    "Part: 1 neoprene gasket p14907. After: 3, 5.",
    "Pull test: pull the horn with the pull tester and check that the casting does not move. Tool: pull tester. "
    "After: 6.",
]

BFR8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load frame", "Set the welded fairlead frame in the frame jig", "frame jig",
     "1 fairlead frame p14914 (base)", 25, None),
    (2, "Press roller bushings", "Press the two roller bushings into the nylon roller", "arbor press",
     "2 roller bushings p14910", 40, "1"),
    (3, "Fit cheek plates", "Bolt the two cheek plates to the frame sides with the countersunk screws",
     "torque driver", "2 cheek plates p14917; 4 M5 countersunk screws p14904", 70, "1"),
    (4, "Insert nylon roller", "Place the bushed nylon roller between the cheek plates", "roller guide",
     "1 nylon roller p14915", 20, "2; 3"),
    (5, "Push axle", "Push the roller axle through the cheek plates and the roller", "soft-face mallet",
     "1 roller axle p14916", 35, "4"),
    (6, "Fit split pin", "Fit the split pin through the axle end and open its legs", "split-pin pliers",
     "1 split pin p14919", 15, "5"),
    (7, "Grease roller", "Grease the roller through the axle nipple", "grease gun", None, 30, "6"),
    (8, "Spin check", "Spin the roller by hand and check it turns freely", "spin tester", None, 45, "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Mooring cleat base MCB8 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only stainless fasteners from the marked bins.")
    for text in MCB8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind573"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: bow fairlead roller BFR8"])
    ws.append([])
    for row in BFR8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 50, 9, 8)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mcb8-assembly.docx")
    make_xlsx(DOCS / "bfr8-routing.xlsx")
