"""Generate the Word and PDF documents of the blind154 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/frh5-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/ghc7-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (wtn8) and the CSV routing sheet (gec3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FRH5_PARAS = [
    "Mount holder plate: clamp the holder plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 holder plate p9120 (base).",
    "Press roller bearings: press the two ball bearings into the roller seats. Tool: arbor press. "
    "Part: 2 ball bearings p9121. After: 1.",
    "Fit drive roller: slide the drive roller onto the drive shaft and lock it with the knurled knob. "
    "Tool: roller gauge. Part: 1 drive roller p9122, 1 knurled knob p9123. After: 2.",
    "Mount pressure arm: fix the pressure arm on the holder plate with the two M5 screws. Tool: torque driver. "
    "Part: 1 pressure arm p9124, 2 M5 screws p9103. After: 1.",
    "Insert tension spring: hook the tension spring between the pressure arm and the plate. Tool: spring hook. "
    "Part: 1 tension spring p9125. After: 4.",
    "Set idler roller: fit the idler roller on the pressure arm axle and secure it with the circlip. "
    "Tool: circlip pliers. Part: 1 idler roller p9126, 1 circlip p9127. After: 3, 5.",
    "Fit wire inlet guide: push the wire inlet guide into the plate bore. Tool: assembly fixture. "
    "Part: 1 wire inlet guide p9128. After: 6.",
    "Feed check: feed a test wire through the holder and check that both rollers grip it evenly. "
    "Tool: test wire spool. After: 7.",
]

GHC7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp coupling body", "Clamp the brass coupling body in the bench vice", "bench vice",
     "1 coupling body p9130 (base)", "0.5", ""),
    ("2", "Press check valve", "Press the check valve into the body inlet", "arbor press",
     "1 check valve p9131", "1", "1"),
    ("3", "Fit O-rings", "Roll the two O-rings onto the body grooves", "O-ring cone",
     "2 O-rings p9132", "1.5", "1"),
    ("4", "Screw hose nipple", "Wrap the nipple thread with PTFE tape and screw it into the inlet", "torque wrench",
     "1 hose nipple p9133; 1 PTFE tape p9134", "1", "2"),
    ("5", "Fit locking sleeve", "Slide the sleeve spring and the locking sleeve over the body", "sleeve mandrel",
     "1 locking sleeve p9135; 1 sleeve spring p9136", "2", "3; 4"),
    ("6", "Leak test", "Pressurise the coupling with argon and check for leaks", "leak tester", "", "3", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Wire feed roller holder FRH5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the rollers free of grease.")
    for text in FRH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind154"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: gas hose coupling GHC7", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in GHC7_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "frh5-assembly.docx")
    make_pdf(DOCS / "ghc7-work-instruction.pdf")
