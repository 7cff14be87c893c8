"""Generate the Word and PDF documents of the blind654 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ich6-assembly.docx (python-docx: heading, a note paragraph and a step table without
times) and docs/tch2-work-instruction.pdf (fpdf2: title and a ruled step table, times in minutes).
The CSV routing sheet (sds9) and the prose instruction (ods3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ICH6_ROWS = [
    ("Step", "Operation", "Description", "Tools", "Parts", "Predecessors"),
    ("1", "Load housing shell", "Place the coil housing shell in the housing fixture, open side up.",
     "housing fixture", "1 coil housing shell p16250 (base)", ""),
    ("2", "Place ferrite disc", "Set the ferrite disc flat into the bottom of the shell.",
     "vacuum pen", "1 ferrite disc p16251", "1"),
    ("3", "Lay charging coil", "Lay the charging coil on the ferrite disc and route its two leads.",
     "coil placer", "1 charging coil p16252", "2"),
    ("4", "Fit rubber feet", "Press the four rubber feet into the underside of the shell.",
     "foot press", "4 rubber feet p16255", "1"),
    ("5", "Solder coil leads", "Solder the coil leads to the shell contacts.", "soldering iron", "", "3"),
    ("6", "Screw coil cover", "Put the coil cover on and drive in the four screws.", "torque driver",
     "1 coil cover p16253; 4 M2 screws p16254", "4; 5"),
    ("7", "Hipot test", "Apply the test voltage between coil and shell and check for breakdown.",
     "hipot tester", "", "6"),
]

TCH2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp travel housing", "Clamp the travel housing in the housing fixture", "housing fixture",
     "1 travel housing p16256 (base)", "0.5", ""),
    ("2", "Insert USB-C board", "Push the USB-C board into the housing rails", "vacuum pen",
     "1 USB-C board p16257", "1", "1"),
    ("3", "Place ferrite disc", "Lay the ferrite disc into the coil recess", "vacuum pen",
     "1 ferrite disc p16251", "0.5", "1"),
    ("4", "Place charging coil", "Set the charging coil on the ferrite disc", "coil placer",
     "1 charging coil p16252", "1", "3"),
    ("5", "Solder coil leads", "Solder the coil leads to the pads of the USB-C board", "soldering iron",
     "", "2", "2; 4"),
    ("6", "Screw lid", "Fit the lid and drive in the two screws", "torque driver",
     "1 lid p16258; 2 M2 screws p16254", "1.5", "5"),
    ("7", "Apply rating label", "Print the rating label and stick it on the lid", "label printer",
     "1 rating label p16259", "0.5", "6"),
    ("8", "Function test", "Charge a test phone and check the charging current", "function tester", "", "2", "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Inductive charger coil housing ICH6 — assembly instruction", level=1)
    doc.add_paragraph("Note: ESD workstation; handle the ferrite discs with gloves.")
    table = doc.add_table(rows=len(ICH6_ROWS), cols=len(ICH6_ROWS[0]))
    table.style = "Table Grid"
    for i, row in enumerate(ICH6_ROWS):
        for j, cell in enumerate(row):
            table.cell(i, j).text = cell
    doc.core_properties.author = "blind654"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: travel charger coil housing TCH2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TCH2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ich6-assembly.docx")
    make_pdf(DOCS / "tch2-work-instruction.pdf")
