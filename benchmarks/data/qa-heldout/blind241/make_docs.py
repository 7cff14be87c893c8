"""Generate the Word and PDF documents of the blind241 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fvh4-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times,
no predecessors: document order) and docs/pth5-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes, After column). The Markdown table (gmb6) and the CSV routing sheet
(bhd9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FVH4_PARAS = [
    "Set base bowl: place the base bowl in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 base bowl p1973 (base).",
    "Insert fluid cartridges: press the two fluid cartridges into the pan and tilt bores. Tool: cartridge press. "
    "Part: 2 fluid cartridges p1974.",
    "Grease pan bearing: apply grease to the pan bearing race. Tool: grease syringe.",
    "Fit counterbalance spring: hook the counterbalance spring into the tilt housing. Tool: spring hook. "
    "Part: 1 counterbalance spring p1975.",
    "Close tilt housing: fit the side cover and drive in the three cover screws. Tool: electric screwdriver. "
    "Part: 3 M2 screws p1965.",
    "Attach pan bar: screw the pan bar into the rosette on the left side. Tool: hex key. "
    "Part: 1 pan bar p1976.",
    "Mount quick-release clamp: fasten the quick-release clamp on the top platform. Tool: hex key. "
    "Part: 1 quick-release clamp p1971.",
    "Drag test: pan and tilt the head through full travel and check the drag is smooth. Tool: torque gauge.",
]

PTH5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp base plate", "Clamp the base plate in the head fixture", "head fixture",
     "1 base plate p1977 (base)", "0.5", ""),
    ("2", "Insert worm gears", "Set both worm gears into the pan and tilt gearboxes", "gear press",
     "2 worm gears p1978", "2", "1"),
    ("3", "Grease gear train", "Grease the worm gears and the pinions", "grease syringe", "", "1", "2"),
    ("4", "Fit crank handles", "Push a crank handle onto each worm shaft and lock it", "hex key",
     "2 crank handles p1979", "1.5", "3"),
    ("5", "Bolt gearbox covers", "Fit the gearbox covers and drive in the six screws", "torque driver",
     "6 M3 screws p1972", "2.5", "3"),
    ("6", "Fit clamp knob", "Thread the clamp knob into the top platform", "hex key",
     "1 clamp knob p1970", "0.5", "4; 5"),
    ("7", "Backlash check", "Turn each crank and measure the play at the platform", "dial gauge", "", "3", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fluid video head FVH4 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the fluid cartridges upright until they are pressed in.")
    for text in FVH4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind241"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: geared pan-tilt head PTH5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PTH5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fvh4-assembly.docx")
    make_pdf(DOCS / "pth5-work-instruction.pdf")
