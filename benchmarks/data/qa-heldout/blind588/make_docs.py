"""Generate the Word and PDF documents of the blind588 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sts6-assembly.docx (python-docx: heading, a note, numbered paragraphs with After
fields, no times) and docs/bdl3-work-instruction.pdf (fpdf2: title, a note line and a ruled
step table, times in minutes). The Markdown table (cxs4) and the prose text (bis7) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

STS6_PARAS = [
    "Clamp cutter shaft: clamp the strip cutter shaft in the stack fixture. Tool: stack fixture. "
    "Part: 1 strip cutter shaft p15151 (base).",
    "Stack cutter discs: thread the strip cutter discs and the spacer rings alternately onto the shaft. "
    "Tool: disc loading mandrel. Part: 10 strip cutter discs p15152, 9 spacer rings p15142. After: 1.",
    "Insert comb strips: push the two comb strips between the discs from below and set their depth. "
    "Tool: comb setting gauge. Part: 2 comb strips p15153. After: 2.",
    "Press shaft bearings: press a sintered bearing onto each end of the shaft. Tool: bearing press. "
    "Part: 2 sintered bearings p15141. After: 2.",
    "Mount drive gear: slide the drive gear onto the shaft journal. Tool: gear mounting sleeve. "
    "Part: 1 drive gear p15150. After: 4.",
    "Run-in test: run the stack with test sheets and check the strip width. Tool: shredder test rig. "
    "After: 3, 5.",
]

BDL3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount interlock body", "Clamp the interlock body in the body fixture", "body fixture",
     "1 interlock body p15158 (base)", "0.5", ""),
    ("2", "Snap in microswitch", "Snap the microswitch into the body pocket", "snap-in fixture",
     "1 microswitch p15143", "0.5", "1"),
    ("3", "Solder switch leads", "Solder the switch leads to the connector pins", "soldering iron",
     "", "1.5", "2"),
    ("4", "Insert latch bolt", "Slide the latch bolt into the guide of the body", "bolt insertion tool",
     "1 latch bolt p15159", "1", "1"),
    ("5", "Fit return spring", "Set the return spring behind the latch bolt", "spring hook",
     "1 return spring p15144", "0.5", "4"),
    ("6", "Close body", "Close the body and drive in the four screws", "torque driver",
     "4 M4 screws p15140", "1", "3; 5"),
    ("7", "Set switch point", "Adjust the switch so it trips at the gap the feeler gauge gives", "feeler gauge",
     "", "1.5", "6"),
    ("8", "Door function test", "Open and close the test bin door and check the switch each time",
     "door test rig", "", "2", "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Strip-cut cutter stack STS6 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the cutter discs by the hub only.")
    for text in STS6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind588"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: bin door interlock BDL3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Safety-relevant assembly: sign the traveller after the door function test.",
             new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 52, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BDL3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sts6-assembly.docx")
    make_pdf(DOCS / "bdl3-work-instruction.pdf")
