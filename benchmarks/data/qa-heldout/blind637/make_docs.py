"""Generate the Word and Excel documents of the blind637 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wtq6-routing.xlsx (openpyxl, title rows and a step table, times in seconds) and
docs/smb7-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order). The Markdown table (hrk3) and the numbered text (heb5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WTQ6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (1, "Seat gear housing", "Place the tilter gear housing in the nest, open side up.", "tilter nest",
     "1 gear housing p15966 (base)", 15, ""),
    (2, "Insert worm gear", "Drop the worm gear into the housing bore.", "gear tweezers",
     "1 worm gear p15967", 30, "1"),
    (3, "Insert crown wheel", "Set the crown wheel on its pin so it meshes with the worm.", "gear tweezers",
     "1 crown wheel p15968", 25, "2"),
    (4, "Press wand hook", "Press the wand hook onto the end of the worm shaft.", "arbor press",
     "1 wand hook p15969", 40, "1"),
    (5, "Grease gears", "Dose a bead of grease on the gear mesh.", "grease dispenser",
     "1 gear grease p15970", 20, "3"),
    (6, "Close housing", "Put the housing cover on and drive in the two screws.", "cordless screwdriver",
     "1 housing cover p15971; 2 M3 pan-head screws p15964", 50, "4; 5"),
    (7, "Hang tilt wand", "Hook the clear tilt wand onto the wand hook.", "wand gauge",
     "1 tilt wand p15972", 20, "6"),
    (8, "Torque check", "Turn the wand and measure the turning torque at the crown wheel.", "torque meter",
     "", 45, "7"),
]

SMB7_PARAS = [
    "Clamp side plate: clamp the side-mount plate in the bracket fixture. Tool: bracket fixture. "
    "Part: 1 side plate p15973 (base).",
    "Press pivot bushing: press the pivot bushing into the hinge eye of the plate. Tool: arbor press. "
    "Part: 1 pivot bushing p15961.",
    "Fit extension arm: slide the extension arm into the slot of the plate. Tool: rubber mallet. "
    "Part: 1 extension arm p15974.",
    "Tighten arm screws: fasten the extension arm with three pan-head screws. Tool: cordless screwdriver. "
    "Part: 3 M3 pan-head screws p15964.",
    "Clip end cap: snap the end cap over the free end of the arm. Tool: snap pliers. "
    "Part: 1 end cap p15975.",
    "Visual check: inspect the bracket for burrs and check the travel of the arm. Tool: inspection gauge.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "WTQ6"
    ws.append(["Routing sheet: wand tilter WTQ6"])
    ws.append(["Worm-gear tilter for 25 mm headrails, clear wand. Times per piece."])
    ws.append([])
    for row in WTQ6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 22, 50, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Side-mount bracket SMB7 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the stamped plates.")
    for text in SMB7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind637"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wtq6-routing.xlsx")
    make_docx(DOCS / "smb7-assembly.docx")
