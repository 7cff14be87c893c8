"""Generate the Excel document of the blind633 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/beq6-work-instruction.docx (python-docx: a heading, an intro paragraph and unnumbered prose
`Operation: description.` paragraphs, tools in prose, times in seconds and minutes, no predecessors) and
docs/dmb9-routing.xlsx (openpyxl: a title row, a note row, a blank row, one step table with
op codes 10-80, times in seconds, a Preceding ops column). The Markdown table (ssq5) and the numbered
plain-text instruction (mbq4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DMB9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
DMB9_ROWS = [
    (10, "Load bracket plate", "Lay the galvanised steel bracket plate in the riveting fixture.", "riveting fixture",
     "1 bracket plate p15907 (base)", 25, None),
    (20, "Rivet mounting ears", "Rivet the two mounting ears to the long edges of the plate.", "rivet gun",
     "2 mounting ears p15908; 4 blind rivets p15909", 95, 10),
    (30, "Press cage nuts", "Press the four cage nuts into the square slots of the plate.", "arbor press",
     "4 cage nuts p15910", 70, 10),
    (40, "Bolt rail hook", "Bolt the rail hook between the mounting ears.", "torque driver",
     "1 rail hook p15911; 2 M8 flange nuts p15905", 85, 20),
    (50, "Screw grounding lug", "Screw the grounding lug to the plate next to the cage nuts with its captive screw.", "torque driver",
     "1 grounding lug p15912", 55, 30),
    (60, "Apply rating label", "Stick the rating label on the face of the plate and roll it flat.", "label roller",
     "1 rating label p15914", 20, "40; 50"),
    (70, "Clip cable holder", "Snap the trunk cable clip onto the rail hook.", "clip pliers",
     "1 trunk cable clip p15915", 15, 60),
    (80, "Final inspection", "Check rivets, hook position and lug torque against the drawing.", "go/no-go gauge",
     "", 60, 70),
]


BEQ6_PARAS = [
    "Set clamp body: place 1 clamp body p15913 in the clamp fixture with the jaw open. "
    "The clamp body is the base part. Time: 20 s.",
    "Insert rubber pads: push 2 rubber pads p15904 into the upper and lower jaw by hand. Time: 35 s.",
    "Press grounding pin: press 1 grounding pin p15906 into the lower jaw using the arbor press. Time: 1 min.",
    "Turn in set screws: turn 2 set screws p15901 into the clamp body using a hex key. Time: 50 s.",
    "Tighten flange nut: run 1 M8 flange nut p15905 onto the clamp bolt and tighten it using a torque wrench. "
    "Time: 1.5 min.",
    "Visual check: inspect the pad seating and the pin height using a magnifier lamp. Time: 40 s.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bifacial module edge clamp BEQ6 — work instruction", level=1)
    doc.add_paragraph("Edge clamp for frameless bifacial glass modules. Work on the ESD mat.")
    for text in BEQ6_PARAS:
        doc.add_paragraph(text)
    doc.core_properties.author = "blind633"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "DMB9 routing"
    ws.append(["Routing sheet: dual microinverter bracket DMB9"])
    ws.append(["Holds two microinverters back to back on one rail. Line 2, riveting cell."])
    ws.append([])
    ws.append(list(DMB9_HEADER))
    for row in DMB9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 64, 18, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "beq6-work-instruction.docx")
    make_xlsx(DOCS / "dmb9-routing.xlsx")
