"""Generate the Word and Excel documents of the blind584 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fcl58-assembly.docx (python-docx: heading, a note paragraph and numbered paragraphs with
Tool / Part / After fields, no times) and docs/mbx63-routing.xlsx (openpyxl: merged title row, one step
table with op codes 10-80, times in seconds, Preceding ops, plus a Notes sheet without steps).
The Markdown table (fgk27-routing.md) and the prose plain text (mmr41-assembly.txt) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FCL58_PARAS = [
    "Load wire form: lay the spring-steel wire form in the bending fixture with the straight leg to the stop. "
    "Tool: bending fixture. Part: 1 wire form p15095 (base).",
    "Bend retaining loop: bend the free end of the wire round the mandrel into the retaining loop. "
    "Tool: loop bender. After: 1.",
    "Press spring tongue: press the spring tongue onto the straight leg until it clicks. "
    "Tool: clip press. Part: 1 spring tongue p15081. After: 2.",
    "Fit damping pads: stick the two rubber damping pads inside the retaining loop. "
    "Tool: pad applicator. Part: 2 rubber damping pads p15082. After: 2.",
    "Dip-coat wire ends: dip both wire ends in the PVC coating and let them drip off. "
    "Tool: dip tank. Part: 1 PVC coating p15096. After: 3, 4.",
    "Pull test: hook the clip on the test guard and pull it to 120 N. Tool: pull tester. After: 5.",
]

MBX63_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
MBX63_ROWS = [
    (10, "Clamp base plate", "Clamp the steel base plate in the bracket fixture, slots to the front.",
     "bracket fixture", "1 base plate p15086 (base)", 30, ""),
    (20, "Press threaded inserts", "Press the four threaded inserts into the corner holes of the base plate.",
     "insert press", "4 threaded inserts p15087", 60, "10"),
    (30, "Bolt side gusset", "Bolt the side gusset to the rear edge of the plate with two screws.",
     "torque driver", "1 side gusset p15088; 2 M6 hex screws p15089", 75, "10"),
    (40, "Mount rubber isolators", "Push the four rubber isolators into the inserts until the collars sit flat.",
     "isolator tool", "4 rubber isolators p15090", 80, "20"),
    (50, "Attach motor cradle", "Set the motor cradle on the isolators and tighten the four flange nuts.",
     "torque driver", "1 motor cradle p15091; 4 M8 flange nuts p15092", 95, "30; 40"),
    (60, "Fit earth strap", "Fasten the braided earth strap between cradle and base plate.",
     "nut runner", "1 earth strap p15093", 45, "50"),
    (70, "Apply type label", "Stick the type label on the outside of the gusset.",
     "label printer", "1 type label p15094", 20, "60"),
    (80, "Final inspection", "Check that every isolator is seated and every nut carries its torque mark.",
     "inspection mirror", "", 50, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Wire guard retaining clip FCL58 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the wire forms.")
    for text in FCL58_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind584"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: motor cradle bracket MBX63"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(MBX63_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in MBX63_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 72, 18, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Revision A. Isolators are Shore 60A; store them away from oil."
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fcl58-assembly.docx")
    make_xlsx(DOCS / "mbx63-routing.xlsx")
