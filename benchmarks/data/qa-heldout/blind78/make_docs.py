"""Generate the Word and PDF documents of the blind78 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pka8-assembly.docx (python-docx, heading and numbered paragraphs, no times, no After:
the steps follow document order) and docs/sns5-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (gtm4) and the CSV routing sheet (bdp2) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PKA8_PARAS = [
    "Clamp key lever: clamp the wooden key lever in the key frame jig. Tool: key frame jig. "
    "Part: 1 key lever p7321 (base).",
    "Glue key bushings: glue the two felt bushings into the balance and front mortises. Tool: glue applicator. "
    "Part: 2 felt bushings p7322, 1 wood glue p7323.",
    "Insert key weights: press the three lead key weights into the side of the key lever. Tool: arbor press. "
    "Part: 3 key weights p7328.",
    "Fit capstan screw: turn the capstan screw into the back of the key lever. Tool: capstan wrench. "
    "Part: 1 capstan screw p7324.",
    "Mount wippen: screw the wippen onto the flange rail. Tool: torque driver. "
    "Part: 1 wippen p7325, 1 flange screw p7326.",
    "Attach hammer: fit the hammer shank with its hammer head on the hammer flange. Tool: flange spacer. "
    "Part: 1 hammer p7327.",
    "Regulate let-off: set the let-off button so that the hammer escapes 2 mm before the string. "
    "Tool: regulating tool.",
]

SNS5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp strainer body", "Clamp the strainer body in the strainer fixture", "strainer fixture",
     "1 strainer body p7331 (base)", "0.5", ""),
    ("2", "Insert throw-off lever", "Set the throw-off lever in the body and press the pivot pin", "pin press",
     "1 throw-off lever p7332; 1 pivot pin p7333", "1", "1"),
    ("3", "Fit cam spring", "Hook the cam spring behind the lever cam", "spring hook",
     "1 cam spring p7334", "0.5", "2"),
    ("4", "Mount tension knob", "Turn the adjuster screw into the body and put the tension knob on it", "knob driver",
     "1 tension knob p7335; 1 adjuster screw p7336", "1.5", "1"),
    ("5", "Attach butt plate", "Fix the butt plate to the body with the two screws", "torque driver",
     "1 butt plate p7337; 2 M2 screws p7309", "2", "3; 4"),
    ("6", "Thread snare cord", "Thread the snare cord through the clamp slots", "cord needle",
     "1 snare cord p7338", "1", "5"),
    ("7", "Throw-off function test", "Flip the lever twenty times and check that the snares engage", "stroke tester",
     "", "1.5", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Piano key action PKA8 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the felt parts away from glue drips.")
    for text in PKA8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind78"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: snare strainer SNS5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 80, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SNS5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "pka8-assembly.docx")
    make_pdf(DOCS / "sns5-work-instruction.pdf")
