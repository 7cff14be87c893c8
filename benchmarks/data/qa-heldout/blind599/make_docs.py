"""Generate the Word and Excel documents of the blind599 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sab26-routing.xlsx (openpyxl: title row, empty row, routing table with op codes 10-80,
Time (s), Predecessors) and docs/bcp58-assembly.docx (python-docx: heading, note paragraph,
Word-numbered paragraphs with Tool:/Part: fields, no times, no predecessors: document order).
The Markdown table (rkp41) and the numbered text (asb73) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SAB26_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load bracket plate", "Lay the bracket plate in the bracket fixture, soffit face down.", "bracket fixture",
     "1 bracket plate p15326 (base)", 15, None),
    (20, "Press pivot bushing", "Press the pivot bushing into the plate boss.", "bushing press",
     "1 pivot bushing p15327", 30, "10"),
    (30, "Rivet slide track", "Rivet the slide track to the plate with four blind rivets.", "rivet gun",
     "1 slide track p15328; 4 blind rivets p15329", 50, "10"),
    (40, "Insert arm pivot pin", "Press the arm pivot pin through the bushing.", "pin press",
     "1 arm pivot pin p15330", 25, "20"),
    (50, "Fit slide block", "Slide the slide block into the track and onto the pivot pin.", "bracket fixture",
     "1 slide block p15331", 20, "30; 40"),
    (60, "Fasten end stop", "Fasten the end stop at the open end of the track with two socket screws.", "torque driver",
     "1 end stop p15332; 2 M5 socket screws p15325", 35, "50"),
    (70, "Apply part label", "Print the part label and stick it on the plate.", "label printer",
     "1 part label p15333", 10, "60"),
    (80, "Check slide travel", "Move the slide block over the full track and check the travel.", "travel gauge",
     "", 40, "70"),
]

BCP58_PARAS = [
    "Clamp piston sleeve: clamp the piston sleeve in the soft-jaw vise. Tool: soft-jaw vise. "
    "Part: 1 piston sleeve p15334 (base).",
    "Fit piston O-rings: roll both piston O-rings into the sleeve grooves. Tool: O-ring cone. "
    "Part: 2 piston O-rings p15321.",
    "Press valve seat: press the valve seat into the sleeve bore until it bottoms. Tool: arbor press. "
    "Part: 1 valve seat p15335.",
    "Insert backcheck needle: screw the backcheck needle into the valve seat. Tool: hex key. "
    "Part: 1 backcheck needle p15336.",
    "Fill damping oil: fill the sleeve with damping oil up to the mark. Tool: oil dispenser.",
    "Seal end cap: screw the end cap onto the sleeve and tighten it. Tool: torque driver. "
    "Part: 1 end cap p15337.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SAB26"
    ws.append(["Routing sheet: soffit arm bracket SAB26"])
    ws.append([])
    for row in SAB26_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Backcheck piston BCP58 — assembly instruction", level=1)
    doc.add_paragraph("Note: work on the oil-proof mat; wipe spilled oil at once.")
    for text in BCP58_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind599"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sab26-routing.xlsx")
    make_docx(DOCS / "bcp58-assembly.docx")
