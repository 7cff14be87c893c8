"""Generate the Word and PDF documents of the blind459 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cvl54-assembly.docx (python-docx: heading, a note, numbered List Number paragraphs,
no times, no predecessors: document order) and docs/uad67-work-instruction.pdf (fpdf2: title and
a ruled step table, times in minutes, After column). The Markdown routing (slc21) and the numbered
plain-text instruction (bun38) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CVL54_PARAS = [
    "Load lid dome: place the clear polycarbonate lid dome in the lid fixture, flange up. "
    "Tool: lid fixture. Part: 1 clear lid dome p13011 (base).",
    "Fit lid O-ring: stretch the lid O-ring into the flange groove of the dome. "
    "Tool: O-ring pick. Part: 1 lid O-ring p13001.",
    "Insert vent valve: screw the air vent valve into the centre boss of the dome. "
    "Tool: torque driver. Part: 1 air vent valve p13012.",
    "Snap handle grips: snap the two handle grips onto the dome ribs until they click. "
    "Tool: snap pliers. Part: 2 handle grips p13013.",
    "Apply warning label: roll the pressure warning label onto the flat of the dome. "
    "Tool: label roller. Part: 1 warning label p13014.",
    "Leak test: clamp the lid on the test plate, pressurise it and watch the O-ring seat for bubbles. "
    "Tool: leak test bench.",
]

UAD67_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp adapter body", "Clamp the adapter body in the union vise, pump side down", "union vise",
     "1 adapter body p13015 (base)", "0.5", ""),
    ("2", "Fit union O-ring", "Seat the union O-ring in the adapter face groove", "O-ring pick",
     "1 union O-ring p13006", "0.5", "1"),
    ("3", "Install check flap", "Set the check flap in the bore and press its hinge pin through", "hinge pin press",
     "1 check flap p13016; 1 hinge pin p13017", "1.5", "1"),
    ("4", "Fit reducer bushing", "Thread the reducer bushing into the outlet end", "strap wrench",
     "1 reducer bushing p13018", "1", "1"),
    ("5", "Mount union nut", "Slide the union nut over the adapter and start it on the thread", "nut guide",
     "1 union nut p13007", "1", "2; 3"),
    ("6", "Install drain plug", "Screw the drain plug into the side port", "torque driver",
     "1 drain plug p13019", "0.5", "4; 5"),
    ("7", "Flow check", "Run water through the adapter and check that the flap closes on back-flow",
     "flow test rig", "", "2", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Clear-view strainer lid CVL54 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the dome by its flange only; do not scratch the window.")
    for text in CVL54_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind459"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pump union adapter UAD67", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 84, 32, 60, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in UAD67_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cvl54-assembly.docx")
    make_pdf(DOCS / "uad67-work-instruction.pdf")
