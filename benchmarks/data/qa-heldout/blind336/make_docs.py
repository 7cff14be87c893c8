"""Generate the Word and PDF documents of the blind336 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/fsb5-assembly.docx (python-docx: heading, a note line, numbered paragraphs with After, no times)
and docs/mlt7-work-instruction.pdf (fpdf2: heading and a ruled step table, op codes 10-70, times in seconds,
Predecessors naming op codes). The Markdown table (ktm3) and the prose text (ncb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FSB5_PARAS = [
    "Inspect base casting: check the aluminium star base for porosity and burrs at the leg ends. "
    "Tool: inspection lamp. Part: 1 aluminium star base p10951 (base).",
    "Press taper bushing: press the taper bushing into the centre hub bore until it is flush. "
    "Tool: arbor press. Part: 1 taper bushing p10944. After: 1.",
    "Screw on hub cover: set the hub cover under the hub and drive in the two M8 hex screws. "
    "Tool: torque wrench. Part: 1 hub cover p10959, 2 M8 hex screws p10940. After: 2.",
    "Insert casters: tap a twin-wheel caster into each of the five leg sockets. "
    "Tool: rubber mallet. Part: 5 twin-wheel casters p10950. After: 1.",
    "Pull-out test: pull every caster at 300 N and check that none comes out of its socket. "
    "Tool: pull tester. After: 4.",
    "Final inspection: check the cover screws, the bushing and the caster seating. "
    "Tool: inspection lamp. After: 3, 5.",
]

MLT7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    ("10", "Load mechanism frame", "Place the mechanism frame in the press nest", "press nest",
     "1 mechanism frame p10949 (base)", "20", ""),
    ("20", "Press lock rack", "Press the toothed lock rack into the frame slot", "arbor press",
     "1 lock rack p10952", "35", "10"),
    ("30", "Install lock pawl", "Grease the pawl axle, fit the lock pawl and hook on its return spring",
     "grease gun", "1 lock pawl p10953; 1 return spring p10954", "50", "20"),
    ("40", "Fit spring cartridge", "Preload the main spring cartridge and set it between the frame cheeks",
     "spring compressor", "1 main spring cartridge p10955", "65", "10"),
    ("50", "Bolt on seat plate", "Bolt the seat plate to the frame with four M8 hex screws", "torque wrench",
     "1 seat plate p10946; 4 M8 hex screws p10940", "90", "30; 40"),
    ("60", "Attach release lever", "Clip the release lever onto the pawl shaft", "circlip pliers",
     "1 release lever p10956", "25", "50"),
    ("70", "Lock position test", "Lock the seat in each of the five tilt positions and check for slip",
     "tilt test rig", "", "60", "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Five-star caster base FSB5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the polished base with cotton gloves.")
    for text in FSB5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind336"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: multi-lock tilt mechanism MLT7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 40, 82, 32, 64, 16, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in MLT7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fsb5-assembly.docx")
    make_pdf(DOCS / "mlt7-work-instruction.pdf")
