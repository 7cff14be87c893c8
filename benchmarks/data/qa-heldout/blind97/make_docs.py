"""Generate the Word and Excel documents of the blind97 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/khl9-assembly.docx (python-docx: heading, a note, numbered List Number paragraphs with
Tool/Part/After fields, no times) and docs/tla3-routing.xlsx (openpyxl: merged title row, a step table
with times in seconds as numbers and a Predecessors column, and a Notes sheet without steps).
The Markdown table (bcp6) and the numbered plain text (hmd5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KHL9_PARAS = [
    "Clamp lid frame: clamp the lid frame upside down in the lid fixture. Tool: lid fixture. "
    "Part: 1 lid frame p8521 (base).",
    "Press hinge bushes: press both hinge bushes into the frame lugs. Tool: arbor press. "
    "Part: 2 hinge bushes p8522. After: 1.",
    "Fit lid seal: roll the silicone lid seal into the groove of the frame. Tool: seal roller. "
    "Part: 1 silicone lid seal p8523. After: 1.",
    "Insert hinge pin: line up the lid flap with the lugs and push the hinge pin through the bushes. "
    "Tool: pin pusher. Part: 1 hinge pin p8524, 1 lid flap p8525. After: 2.",
    "Set torsion spring: wind the torsion spring onto the hinge pin and hook both legs. Tool: spring hook. "
    "Part: 1 torsion spring p8526. After: 4.",
    "Mount release button: put the button spring and the release button into the handle recess. "
    "Tool: assembly tweezers. Part: 1 release button p8527, 1 button spring p8528. After: 3.",
    "Screw hinge cover: fit the hinge cover plate and drive in the three screws. Tool: torque driver. "
    "Part: 1 hinge cover plate p8529, 3 stainless screws p8530. After: 5, 6.",
    "Lid opening check: press the release button and check that the lid swings fully open and seals "
    "when closed. Tool: opening gauge. After: 7.",
]

TLA3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (1, "Load side plate", "Place the left side plate in the carriage fixture.", "carriage fixture",
     "1 side plate p8511 (base)", 15, None),
    (2, "Insert guide rod", "Slide the vertical guide rod through the side plate bushing.", "rod pusher",
     "1 guide rod p8512", 20, "1"),
    (3, "Fit bread carriage", "Thread the bread carriage onto the guide rod.", "carriage fixture",
     "1 bread carriage p8513", 30, "2"),
    (4, "Hook return spring", "Hook the return spring between the carriage and the side plate.", "spring hook",
     "1 return spring p8514", 25, "3"),
    (5, "Screw latch magnet", "Screw the latch electromagnet bracket to the side plate.", "torque driver",
     "1 latch electromagnet p8515; 2 M3 screws p8590", 40, "1"),
    (6, "Clip lever arm", "Clip the lever arm onto the carriage tab.", "snap fixture",
     "1 lever arm p8516", 20, "3"),
    (7, "Push on lever knob", "Push the lever knob onto the end of the lever arm.", "knob press",
     "1 lever knob p8517", 10, "6"),
    (8, "Adjust latch gap", "Lower the carriage, fit the keeper plate and set its gap to the magnet.",
     "feeler gauge", "1 keeper plate p8518", 45, "4; 5; 7"),
    (9, "Lever cycle test", "Cycle the lever 20 times; it must latch and spring back every time.",
     "cycle tester", None, 60, "8"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Kettle lid hinge KHL9 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the silicone lid seal with clean gloves only.")
    for text in KHL9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind97"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Toaster lever TLA3 (line 4, rev. A)"
    ws.merge_cells("A1:G1")
    for r, row in enumerate(TLA3_ROWS, start=3):
        for c, val in enumerate(row, start=1):
            if val is not None:
                ws.cell(row=r, column=c, value=val)
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Changed in rev. A: return spring rate raised, cycle test now 20 cycles."
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "khl9-assembly.docx")
    make_xlsx(DOCS / "tla3-routing.xlsx")
