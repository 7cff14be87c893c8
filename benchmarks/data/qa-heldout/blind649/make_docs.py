"""Generate the Word and PDF documents of the blind649 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/nsr3-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/hxr6-work-instruction.pdf (fpdf2, heading and a ruled step table, times in seconds and minutes).
The CSV routing sheet (vpk3) and the prose text (fsp8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NSR3_PARAS = [
    "Place ratchet base: set the nape ratchet base in the assembly fixture, dial side down. Tool: assembly fixture. "
    "Part: 1 ratchet base p16176 (base).",
    "Insert ratchet gear: push the ratchet gear onto the centre post of the base. Tool: gear tweezers. "
    "Part: 1 ratchet gear p16161. After: 1.",
    "Fit pawl: set the pawl in its pocket and hook the pawl spring behind it. Tool: spring hook. "
    "Part: 1 pawl p16162, 1 pawl spring p16163. After: 1.",
    "Thread nape strap: feed both ends of the nape strap through the ratchet slots so the teeth mesh with the gear. "
    "Tool: threading hook. Part: 1 nape strap p16177. After: 2, 3.",
    "Close cover: snap the ratchet cover over the gear and drive in the two screws. Tool: torque driver. "
    "Part: 1 ratchet cover p16178, 2 plastic screws p16166. After: 4.",
    "Click test: turn the dial both ways and check the click torque at each end of the strap travel. "
    "Tool: torque gauge. After: 5.",
]

HXR6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    ("1", "Load headband", "Lay the rear headband in the ratchet fixture", "ratchet fixture",
     "1 rear headband p16160 (base)", "20 s", ""),
    ("2", "Insert ratchet gear", "Drop the ratchet gear into the housing cup", "gear tweezers",
     "1 ratchet gear p16161", "30 s", "1"),
    ("3", "Fit pawl and spring", "Set the pawl beside the gear and hook its spring in place", "spring hook",
     "1 pawl p16162; 1 pawl spring p16163", "45 s", "2"),
    ("4", "Thread strap ends", "Thread both sliding strap ends through the housing guides", "threading hook",
     "2 sliding straps p16164", "1 min", "1"),
    ("5", "Close housing", "Put the housing cover on and drive in the three screws", "torque driver",
     "1 housing cover p16165; 3 plastic screws p16166", "40 s", "3; 4"),
    ("6", "Press adjustment knob", "Press the knob onto the gear shaft until it clicks", "arbor press",
     "1 adjustment knob p16167", "25 s", "5"),
    ("7", "Clip sweatband", "Clip the sweatband onto the front band", "clip pliers",
     "1 sweatband p16168", "35 s", "1"),
    ("8", "Ratchet function test", "Turn the knob through its full range and check the click torque", "torque gauge",
     "", "1.5 min", "6; 7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Nape strap ratchet NSR3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the gear and pawl free of grease.")
    for text in NSR3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind649"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: helmet harness ratchet HXR6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 30, 66, 16, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HXR6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "nsr3-assembly.docx")
    make_pdf(DOCS / "hxr6-work-instruction.pdf")
