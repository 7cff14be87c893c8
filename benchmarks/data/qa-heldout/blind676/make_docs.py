"""Generate the Word and PDF documents of the blind676 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gbh9-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times,
no predecessors: document order) and docs/tsm2-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (sbh4) and the CSV routing sheet (bsm7) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GBH9_PARAS = [
    "Mount gear housing: clamp the gear housing in the gearbox fixture. Tool: gearbox fixture. "
    "Part: 1 gear housing p16632 (base).",
    "Insert planet gears: set the three planet gears on their pins around the sun gear. Tool: gear tweezers. "
    "Part: 3 planet gears p16633.",
    "Grease gear train: apply a thin bead of grease to the gear teeth. Tool: grease dispenser. "
    "Part: 1 gear grease p16634.",
    "Press output shaft: press the output shaft through the planet carrier. Tool: arbor press. "
    "Part: 1 output shaft p16635.",
    "Close gear cover: fit the gear cover and drive in the three screws. Tool: torque driver. "
    "Part: 1 gear cover p16636, 3 M2 screws p16625.",
    "Clip brush arms: clip the three brush arms onto the hub end of the output shaft. Tool: hub fixture. "
    "Part: 3 brush arms p16623.",
    "Noise test: run the gearbox at full speed on the spin test rig and listen for gear noise. "
    "Tool: spin test rig.",
]

TSM2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp switch holder", "Clamp the switch holder in the holder fixture", "holder fixture",
     "1 switch holder p16637 (base)", "0.5", ""),
    ("2", "Snap tact switch", "Snap the tact switch into the holder", "snap fixture",
     "1 tact switch p16638", "0.5", "1"),
    ("3", "Fit rubber boot", "Pull the rubber boot over the switch plunger", "boot expander",
     "1 rubber boot p16639", "1", "2"),
    ("4", "Plug harness", "Plug the wire harness into the holder connector", "harness comb",
     "1 wire harness p16630", "1.5", "1"),
    ("5", "Screw holder to bumper frame", "Fasten the holder to the bumper frame with two screws", "torque driver",
     "2 M2 screws p16625", "1", "3; 4"),
    ("6", "Click test", "Press the bumper and check that the switch clicks and conducts", "continuity tester",
     "", "2", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Geared side brush hub GBH9 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear nitrile gloves while greasing.")
    for text in GBH9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind676"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: tact bumper switch mount TSM2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 48, 80, 34, 56, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TSM2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "gbh9-assembly.docx")
    make_pdf(DOCS / "tsm2-work-instruction.pdf")
