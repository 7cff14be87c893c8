"""Generate the Word and PDF documents of the blind44 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ots3-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/lgs6-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (dhh7) and the CSV routing sheet (ssc5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

OTS3_PARAS = [
    "Mount handle body: clamp the handle body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 handle body p4821 (base).",
    "Insert battery contacts: press both battery contacts into the handle. Tool: contact pliers. "
    "Part: 2 battery contacts p4822. After: 1.",
    "Fit LED module: place the LED module on the handle neck. Tool: ESD tweezers. "
    "Part: 1 LED module p4823. After: 1.",
    "Solder LED leads: solder the LED leads to the contact tabs. Tool: soldering iron. After: 2, 3.",
    "Attach otoscope head: set the head on the neck and tighten the two head screws. Tool: torque driver. "
    "Part: 1 otoscope head p4824, 2 head screws p4827. After: 4.",
    "Insert magnifier lens: seat the magnifier lens in the head window. Tool: lens suction cup. "
    "Part: 1 magnifier lens p4825. After: 5.",
    "Mount speculum: push the speculum onto the head tip until it locks. Tool: assembly fixture. "
    "Part: 1 speculum p4826. After: 6.",
    "Light test: switch on and measure the illuminance at the speculum tip. Tool: lux meter. After: 7.",
]

LGS6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp blade", "Clamp the laryngoscope blade in the blade fixture", "blade fixture",
     "1 laryngoscope blade p4831 (base)", "0.5", ""),
    ("2", "Insert light guide", "Push the fibre light guide into the blade channel", "guide press",
     "1 fibre light guide p4832", "1.5", "1"),
    ("3", "Cure adhesive", "Dose the UV adhesive at the guide exit and cure it", "UV curing lamp",
     "1 UV adhesive p4833", "2", "2"),
    ("4", "Press hinge pin", "Press the hinge pin through the blade heel", "bearing press",
     "1 hinge pin p4834", "1", "1"),
    ("5", "Fit latch spring", "Set the latch ball and the latch spring into the heel bore", "spring hook",
     "1 latch spring p4835; 1 latch ball p4837", "0.5", "4"),
    ("6", "Mount hook-on fitting", "Press the hook-on fitting over the hinge pin", "bearing press",
     "1 hook-on fitting p4836", "1", "3; 5"),
    ("7", "Light check", "Hook the blade on a test handle and measure the light output", "lux meter", "", "1", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Otoscope OTS3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap at this station.")
    for text in OTS3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind44"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: laryngoscope blade LGS6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LGS6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ots3-assembly.docx")
    make_pdf(DOCS / "lgs6-work-instruction.pdf")
