"""Generate the Word and Excel documents of the blind148 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mhg5-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/sdp4-routing.xlsx (openpyxl, one sheet, op codes 10-80,
times in seconds, preceding ops). The Markdown table (trb2) and the numbered text (trh8) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MHG5_PARAS = [
    "Mount hinge leaf: clamp the fixed hinge leaf in the hinge fixture. Tool: hinge fixture. "
    "Part: 1 fixed hinge leaf p5490 (base).",
    "Press hinge pin: lay the moving leaf on the fixed leaf and press the hinge pin through both knuckles. "
    "Tool: arbor press. Part: 1 moving hinge leaf p5491, 1 hinge pin p5492.",
    "Fit friction washers: slide the two friction washers onto the pin ends. Tool: washer tweezers. "
    "Part: 2 friction washers p5493.",
    "Rivet pin head: rivet over the pin head so the washers are locked. Tool: orbital riveter.",
    "Attach mirror clip: fix the mirror clip to the moving leaf with the two screws. Tool: torque driver. "
    "Part: 1 mirror clip p5494, 2 M4 stainless screws p5475.",
    "Swing test: swing the moving leaf through its full travel and check the holding torque. "
    "Tool: torque gauge.",
]

SDP4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load pump housing", "Set the pump housing in the pump nest", "pump nest",
     "1 pump housing p5480 (base)", 10, ""),
    (20, "Insert return spring", "Drop the return spring into the housing bore", "spring tweezers",
     "1 return spring p5481", 12, "10"),
    (30, "Fit piston", "Push the piston with its lip seal onto the spring", "piston press",
     "1 piston p5482; 1 lip seal p5483", 25, "20"),
    (40, "Insert check balls", "Drop the two check valve balls into the valve seats", "ball feeder",
     "2 check valve balls p5484", 18, "10"),
    (50, "Press valve cap", "Press the valve cap into the housing until it clicks", "arbor press",
     "1 valve cap p5485", 20, "30; 40"),
    (60, "Mount nozzle head", "Screw the nozzle head onto the piston stem", "nozzle wrench",
     "1 nozzle head p5486", 15, "50"),
    (70, "Attach dip tube", "Push the dip tube onto the housing inlet", "tube guide",
     "1 dip tube p5487", 10, "50"),
    (80, "Leak test", "Pump water through the assembly and check for drips", "leak tester", "", 40, "60; 70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Mirror hinge MHG5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the chrome leaves with cotton gloves.")
    for text in MHG5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind148"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SDP4 routing"
    ws.append(["Soap dispenser pump SDP4"])
    ws.append([])
    for row in SDP4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mhg5-assembly.docx")
    make_xlsx(DOCS / "sdp4-routing.xlsx")
