"""Generate the Word and PDF documents of the blind543 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mbt4-assembly.docx (python-docx: heading, a note, Word-numbered paragraphs with
Tool/Part/After fields, no times) and docs/rdr3-work-instruction.pdf (fpdf2: title and a ruled
routing table with op codes 10-80, times in minutes, a Preceding ops column).
The Markdown table (drl6) and the prose text (mmt2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MBT4_PARAS = [
    "Clamp base plate: clamp the tensioner base plate in the tensioner fixture. Tool: tensioner fixture. "
    "Part: 1 tensioner base plate p14410 (base).",
    "Press pivot bushing: press the pivot bushing into the bore of the base plate. Tool: arbor press. "
    "Part: 1 pivot bushing p14411. After: 1.",
    "Fit torsion spring: set the torsion spring over the bushing with its long leg in the plate slot. "
    "Tool: spring hook. Part: 1 torsion spring p14413. After: 2.",
    "Fit tensioner arm: put the tensioner arm on the bushing and wind it a quarter turn against the spring. "
    "Tool: winding lever. Part: 1 tensioner arm p14412. After: 3.",
    "Mount idler pulley: bolt the idler pulley to the end of the arm with the shoulder bolt. Tool: torque wrench. "
    "Part: 1 idler pulley p14414, 1 M8 shoulder bolt p14415. After: 4.",
    "Fasten mounting screws: drive the four socket head screws through the base plate into the motor bracket. "
    "Tool: hex key. Part: 4 M6 socket head screws p14416. After: 1.",
    "Release tensioner arm: pull the transport pin so that the arm swings the pulley onto the belt. "
    "Tool: pin puller. After: 5, 6.",
    "Belt tension check: measure the belt tension at the free span. Tool: belt tension meter. After: 7.",
]

RDR3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    ("10", "Clamp rear tube", "Clamp the rear roller tube in the roller fixture", "roller fixture",
     "1 rear roller tube p14407 (base)", "0.5", ""),
    ("20", "Insert axle", "Push the through axle into the tube until both ends stand out equally", "axle guide",
     "1 through axle p14409", "1", "10"),
    ("30", "Press left bearing", "Press a ball bearing into the left tube end", "bearing press",
     "1 ball bearing p14402", "0.75", "20"),
    ("40", "Press right bearing", "Press a ball bearing into the right tube end", "bearing press",
     "1 ball bearing p14402", "0.75", "20"),
    ("50", "Fit retaining rings", "Set a retaining ring in front of each bearing", "circlip pliers",
     "2 retaining rings p14403", "1", "30; 40"),
    ("60", "Press end caps", "Press an end cap into each tube end", "cap press",
     "2 end caps p14406", "0.5", "50"),
    ("70", "Thread tensioning bolts", "Run a tensioning bolt into each axle end by two turns", "ratchet wrench",
     "2 tensioning bolts p14408", "1", "60"),
    ("80", "Concentricity check", "Turn the roller and read the runout at the tube centre", "dial indicator",
     "", "1.5", "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Motor belt tensioner MBT4 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the transport pin in the arm until step 7.")
    for text in MBT4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind543"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: rear deck roller RDR3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 40, 80, 32, 58, 18, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in RDR3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mbt4-assembly.docx")
    make_pdf(DOCS / "rdr3-work-instruction.pdf")
