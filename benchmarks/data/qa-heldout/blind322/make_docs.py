"""Generate the Word and Excel documents of the blind322 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lhg2-work-instruction.docx (python-docx, heading and Word-numbered paragraphs, times mixed
s and min, After references) and docs/kbc7-routing.xlsx (openpyxl, product line above a step table,
op codes 10-80, times in seconds as numbers). The Markdown table (kbc4) and the prose text (lhs5)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LHG2_PARAS = [
    "Clamp lid frame: clamp the lid frame in the hinge fixture, hinge side towards you. Tool: hinge fixture. "
    "Part: 1 lid frame p10733 (base). Time: 20 s.",
    "Insert torsion spring: hook the torsion spring over the hinge boss with the long leg on the frame stop. "
    "Tool: spring hook. Part: 1 torsion spring p10734. Time: 40 s. After: 1.",
    "Fit rotary damper: push the rotary damper into the damper pocket until the tab clicks. Tool: arbor press. "
    "Part: 1 rotary damper p10735. Time: 1 min. After: 1.",
    "Press hinge pin: press the hinge pin through the frame, the spring and the damper. Tool: pin press. "
    "Part: 1 hinge pin p10736. Time: 30 s. After: 2, 3.",
    "Fit release button: snap the release button into the lid top. Tool: hinge fixture. "
    "Part: 1 release button p10737. Time: 25 s. After: 4.",
    "Screw hinge cover: fit the hinge cover and drive in both screws. Tool: torque driver. "
    "Part: 1 hinge cover p10738, 2 self-tapping screws p10726. Time: 45 s. After: 5.",
    "Cycle test: open and close the lid twenty times and check that the spring returns it. "
    "Tool: lid cycle tester. Time: 3 min. After: 6.",
]

KBC7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load connector body", "Set the connector body in the connector nest.", "connector nest",
     "1 connector body p10727 (base)", 15, None),
    (20, "Insert contact sleeve", "Press the contact sleeve into the centre bore.", "pin press",
     "1 contact sleeve p10728", 30, "10"),
    (30, "Fit spring contacts", "Set the three spring contacts in their slots.", "contact pliers",
     "3 spring contacts p10729", 45, "20"),
    (40, "Mount steam thermostat", "Clip the steam thermostat onto the body bracket.", "clip pliers",
     "1 steam thermostat p10730", 40, "10"),
    (50, "Press seal ring", "Press the silicone seal ring into the groove around the body.", "seal press",
     "1 silicone seal ring p10731", 25, "40"),
    (60, "Solder thermostat leads", "Solder the thermostat leads to the spring contacts.", "soldering iron",
     None, 50, "30; 50"),
    (70, "Screw retaining plate", "Fit the retaining plate and drive in the two screws.", "torque driver",
     "1 retaining plate p10732; 2 self-tapping screws p10726", 35, "60"),
    (80, "Continuity test", "Check continuity from each spring contact through the thermostat.",
     "continuity tester", None, 30, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Flip lid hinge LHG2 — work instruction", level=1)
    doc.add_paragraph("Note: grease the hinge boss before the spring goes on.")
    for text in LHG2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind322"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Kettle body connector KBC7"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Line K3, station 2"
    start = 4
    for i, row in enumerate(KBC7_ROWS):
        for j, val in enumerate(row):
            c = ws.cell(row=start + i, column=1 + j, value=val)
            if i == 0:
                c.font = Font(bold=True)
    for col, w in zip("ABCDEFG", (6, 26, 54, 18, 46, 9, 13)):
        ws.column_dimensions[col].width = w
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "lhg2-work-instruction.docx")
    make_xlsx(DOCS / "kbc7-routing.xlsx")
