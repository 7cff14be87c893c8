"""Generate the Word and PDF documents of the blind40 held-out set (run from this folder).

    python make_docs.py      # needs python-docx and fpdf2

Writes docs/qcp9-work-instruction.docx (python-docx: a heading and Word-numbered paragraphs, no
times, no predecessors) and docs/afr6-routing.pdf (fpdf2: a heading and a ruled step table with
op codes and times in minutes). The Markdown table and the CSV routing sheet are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QCP9_PARAS = [
    "Clamp coupler body: clamp the coupler body in the soft jaws of the bench vice. Tool: bench vice. "
    "Part: 1 coupler body p4641.",
    "Insert valve poppet: drop the valve poppet into the body bore, cone first. Tool: tweezers. "
    "Part: 1 valve poppet p4642.",
    "Fit poppet spring: set the poppet spring on the poppet and push it home. Tool: spring guide. "
    "Part: 1 poppet spring p4643.",
    "Fit sleeve seal: roll the sleeve seal into the inner groove of the body. Tool: O-ring tool. "
    "Part: 1 sleeve seal p4644.",
    "Load locking balls: place the locking balls into the radial holes of the body. Tool: ball loading magnet. "
    "Part: 6 locking balls p4645.",
    "Slide on locking sleeve: press the locking sleeve with its sleeve spring over the balls. Tool: arbor press. "
    "Part: 1 locking sleeve p4646, 1 sleeve spring p4647.",
    "Fit retaining ring: snap the retaining ring into the groove in front of the sleeve. Tool: circlip pliers. "
    "Part: 1 retaining ring p4648.",
    "Connect check: couple and uncouple the test nipple five times and check the lock. Tool: test nipple gauge.",
]

AFR6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("10", "Mount regulator body", "Clamp the regulator body in the fixture", "body fixture",
     "1 regulator body p4661", "0.5", ""),
    ("20", "Insert filter element", "Push the sintered filter element onto the spigot", "insertion mandrel",
     "1 filter element p4662", "0.75", "10"),
    ("30", "Fit deflector", "Snap the swirl deflector under the filter seat", "insertion mandrel",
     "1 deflector p4663", "0.5", "10"),
    ("40", "Mount filter bowl", "Screw the bowl with its O-ring into the body", "bowl wrench",
     "1 filter bowl p4664; 1 bowl O-ring p4665", "1", "20, 30"),
    ("50", "Fit drain valve", "Screw the condensate drain valve into the bowl", "hex key",
     "1 drain valve p4666", "0.5", "40"),
    ("60", "Install regulating diaphragm", "Lay in the diaphragm and the control spring", "assembly pliers",
     "1 regulating diaphragm p4667; 1 control spring p4668", "1.25", "10"),
    ("70", "Fit bonnet", "Put the bonnet on and tighten the four screws", "torque wrench",
     "1 bonnet p4669; 4 bonnet screws p4670", "1.5", "60"),
    ("80", "Mount pressure gauge", "Screw the gauge into the gauge port", "open-end wrench",
     "1 pressure gauge p4671", "0.5", "70"),
    ("90", "Set and test", "Set 6 bar outlet pressure on the air test bench and check the drain", "air test bench",
     "", "2", "50, 80"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: quick coupling QCP9", level=1)
    doc.add_paragraph("Hydraulic quick coupling, ISO 7241-A, coupler half.")
    for text in QCP9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind40"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Assembly routing: air filter regulator AFR6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 45, 80, 35, 70, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in AFR6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "qcp9-work-instruction.docx")
    make_pdf(DOCS / "afr6-routing.pdf")
