"""Generate the Word and Excel documents of the blind703 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsl5-work-instruction.docx (python-docx, heading, a note and numbered paragraphs, no times,
no predecessors: document order) and docs/rab2-routing.xlsx (openpyxl, a title row and a step table with
op codes 10-50, times in minutes). The Markdown table (hdl4) and the numbered text (rsa8) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSL5_PARAS = [
    "Mount latch body: place the slam latch body in the latch fixture. Tool: latch fixture. "
    "Part: 1 slam latch body p17076 (base).",
    "Insert rotary catch: drop the rotary catch onto its stud in the body. Tool: pawl pliers. "
    "Part: 1 rotary catch p17077.",
    "Fit return spring: hook the return spring between the catch and the body. Tool: spring hook. "
    "Part: 1 pawl spring p17062.",
    "Grease catch: grease the catch teeth and the stud. Tool: grease gun. Part: 1 lithium grease p17064.",
    "Close housing: lay the cover plate on the body and set the three rivets. Tool: rivet gun. "
    "Part: 1 cover plate p17065, 3 stainless rivets p17066.",
    "Cycle test: slam the latch onto the test striker twenty times and check that it catches. "
    "Tool: latch test rig.",
]

RAB2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors"),
    (10, "Load anchor block", "Set the cast anchor block in the welding jig.", "welding jig",
     "1 cast anchor block p17078 (base)", 0.5, ""),
    (20, "Weld spring seat", "Weld the spring seat onto the top face of the block.", "MIG welder",
     "1 spring seat p17079", 2, "10"),
    (30, "Press bushings", "Press both nylon bushings into the block bore.", "arbor press",
     "2 nylon bushings p17071", 0.75, "20"),
    (40, "Bolt to ramp frame", "Bolt the block to the ramp frame with washers under each bolt head.",
     "torque wrench", "4 M8 bolts p17068; 4 lock washers p17069", 1.5, "30"),
    (50, "Zinc spray weld seam", "Spray cold zinc over the weld seam.", "zinc spray gun", "", 1, "40"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Trailer door slam latch TSL5 — work instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the latch body.")
    for text in TSL5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind703"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "RAB2"
    ws.append(["Ramp spring anchor block RAB2"])
    ws.append([])
    for row in RAB2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsl5-work-instruction.docx")
    make_xlsx(DOCS / "rab2-routing.xlsx")
