"""Generate the Word and PDF documents of the blind645 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbc8-assembly.docx (python-docx: a heading, a note paragraph and Word list-numbered
paragraphs, no times) and docs/nrt5-work-instruction.pdf (fpdf2: a heading and a ruled step
table with op codes 10-70 and times in seconds). The Markdown table (hbc3) and the numbered
plain-text instruction (nrl2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBC8_PARAS = [
    "Load carrier casting: place the rear carrier casting in the hub fixture. Tool: hub fixture. "
    "Part: 1 rear carrier casting p16107 (base).",
    "Press bearings: press both ball bearings into the casting bore, one after the other. Tool: arbor press. "
    "Part: 2 ball bearings p16101. After: 1.",
    "Insert circlip: snap the internal circlip into the groove behind the bearings. Tool: circlip pliers. "
    "Part: 1 internal circlip p16108. After: 2.",
    "Mount hub flange: set the hub flange on the casting face and tighten the four flange bolts crosswise. "
    "Tool: torque wrench. Part: 1 hub flange p16109, 4 flange bolts p16110. After: 1.",
    "Press lip seal: drive the lip seal into the casting mouth. Tool: seal driver. "
    "Part: 1 lip seal p16105. After: 3, 4.",
    "Grease bearings: pump grease into the bearing cavity through the flange port. Tool: grease gun. After: 5.",
    "Run-out check: turn the flange and read the axial run-out on the dial. Tool: dial gauge. After: 6.",
]

NRT5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Load retainer plate", "Place the retainer plate in the press nest", "retainer nest",
     "1 retainer plate p16111 (base)", "12", ""),
    ("20", "Press locating pin", "Press the locating pin into the plate bore", "arbor press",
     "1 locating pin p16112", "25", "10"),
    ("30", "Fit spring clip", "Clip the spring clip onto the end of the locating pin", "clip applicator",
     "1 spring clip p16113", "18", "20"),
    ("40", "Insert axle nut", "Drop the axle nut into the hex socket of the plate", "nut pliers",
     "1 nylock axle nut p16114", "15", "10"),
    ("50", "Rivet tab washer", "Rivet the tab washer to the plate over the nut", "rivet press",
     "1 tab washer p16115; 2 rivets p16116", "35", "30; 40"),
    ("60", "Torque check", "Run the retainer onto the test axle and check the breakaway torque", "torque wrench",
     "", "40", "50"),
    ("70", "Laser mark lot code", "Mark the lot code on the plate face", "laser marker", "", "20", "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Golf trolley rear wheel hub bearing carrier HBC8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the castings.")
    for text in HBC8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind645"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: golf trolley axle nut retainer NRT5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 38, 82, 30, 62, 16, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in NRT5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hbc8-assembly.docx")
    make_pdf(DOCS / "nrt5-work-instruction.pdf")
