"""Generate the PDF and Word documents of the blind7 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/gsp2-work-instruction.pdf (fpdf2, a heading and a ruled step table) and
docs/sdt5-assembly.docx (python-docx, a heading and numbered prose paragraphs, no table).
The CSV routing sheet and the Markdown table in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GSP2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    ("1", "Mount tank", "Place the tank upright in the holding fixture", "tank holding fixture", "1 tank body p2401", "20"),
    ("2", "Fit pump cylinder", "Push the pump cylinder with its O-ring into the tank neck", "hand press",
     "1 pump cylinder p2402; 1 O-ring p2403", "35"),
    ("3", "Insert plunger", "Grease the piston seal and insert the plunger into the cylinder", "grease dispenser",
     "1 plunger p2404; 1 piston seal p2405", "40"),
    ("4", "Attach handle", "Screw the pump handle to the plunger rod", "electric screwdriver",
     "1 pump handle p2406; 2 self-tapping screws p2407", "30"),
    ("5", "Connect hose", "Push the hose onto the tank outlet and close both clamps", "hose clamp pliers",
     "1 spray hose p2408; 2 hose clamps p2409", "45"),
    ("6", "Fit spray lance", "Screw the lance and the adjustable nozzle onto the hose end", "open-end wrench",
     "1 spray lance p2410; 1 adjustable nozzle p2411", "50"),
    ("7", "Pressure test", "Pressurise to 3 bar, hold and check every joint for leaks", "leak tester", "", "90"),
]

SDT5_PARAS = [
    "Fit base plate: lay the mounting base plate face down in the nest. Tool: assembly nest. "
    "Part: 1 base plate p2420. Time: 15 s.",
    "Place circuit board: snap the detector circuit board onto the posts of the base plate. Tool: ESD tweezers. "
    "Part: 1 circuit board p2421. Time: 40 s.",
    "Press optical chamber: press the optical chamber with its insect screen onto the board. Tool: arbor press. "
    "Part: 1 optical chamber p2422, 1 insect screen p2423. Time: 35 s.",
    "Solder sounder: solder the two leads of the piezo sounder to the board pads. Tool: soldering iron. "
    "Part: 1 piezo sounder p2424. Time: 1 min.",
    "Close cover: put the front cover on and drive in the three screws. Tool: electric screwdriver. "
    "Part: 1 front cover p2425, 3 self-tapping screws p2407. Time: 45 s.",
    "Alarm test: insert the lithium battery and trigger the alarm inside the smoke test box. Tool: smoke test box. "
    "Part: 1 lithium battery p2426. Time: 1.5 min.",
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: garden sprayer GSP2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 88, 38, 70, 18), text_align="LEFT", first_row_as_headings=True) as table:
        for row in GSP2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Smoke detector SDT5", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap at this station.")
    for text in SDT5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind7"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "gsp2-work-instruction.pdf")
    make_docx(DOCS / "sdt5-assembly.docx")
