"""Generate the Word and PDF documents of the blind283 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/swb3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
precedence: document order) and docs/crg6-work-instruction.pdf (fpdf2, ruled step table, times
in minutes). The Markdown table (ply4) in docs/ is written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SWB3_PARAS = [
    "Clamp swivel housing: clamp the swivel housing in the bracket vise. Tool: bracket vise. "
    "Part: 1 swivel housing p10074 (base).",
    "Press thrust bearing: press the thrust bearing into the housing bore. Tool: bearing press. "
    "Part: 1 thrust bearing p10075.",
    "Insert swivel shaft: push the swivel shaft through the bearing and fit the circlip. Tool: circlip pliers. "
    "Part: 1 swivel shaft p10076, 1 circlip p10077.",
    "Mount pulley fork: bolt the pulley fork to the shaft flange with two nuts. Tool: torque wrench. "
    "Part: 1 pulley fork p10078, 2 nylock nuts p10067.",
    "Fit fork guard: screw the cable guard onto the pulley fork. Tool: hex key. "
    "Part: 1 cable guard p10064, 2 button head screws p10065.",
    "Stick rating label: stick the load rating label on the housing. Tool: label roller. "
    "Part: 1 load rating label p10079.",
    "Swivel check: turn the fork through a full turn and check that it swivels freely. Tool: swivel gauge.",
]

CRG6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount carriage frame", "Clamp the carriage frame in the carriage jig", "carriage jig",
     "1 carriage frame p10068 (base)", "0.5", ""),
    ("2", "Press linear bushings", "Press the four linear bushings into the frame bores", "bearing press",
     "4 linear bushings p10069", "2", "1"),
    ("3", "Grease bushings", "Grease the inside of each bushing", "grease gun",
     "1 bushing grease p10070", "1", "2"),
    ("4", "Mount top sheave", "Set the top sheave on its axle and tighten the nut", "torque wrench",
     "1 top sheave p10071; 1 nylock nut p10067", "1.5", "1"),
    ("5", "Fit selector bracket", "Screw the selector pin bracket under the frame", "hex key",
     "1 selector bracket p10072; 4 button head screws p10065", "1", "4"),
    ("6", "Snap rod wipers", "Snap the two rod wipers onto the bushing ends", "wiper tool",
     "2 rod wipers p10073", "0.5", "3; 5"),
    ("7", "Slide test", "Run the carriage along the test guide rods and check for binding", "guide rod test rig",
     "", "1", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Swivel pulley bracket SWB3 — assembly instruction", level=1)
    for text in SWB3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind283"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: weight-stack carriage CRG6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in CRG6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "swb3-assembly.docx")
    make_pdf(DOCS / "crg6-work-instruction.pdf")
