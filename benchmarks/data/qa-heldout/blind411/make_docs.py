"""Generate the Word and PDF documents of the blind411 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/phm3-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times and no
predecessors: document order) and docs/qdv6-work-instruction.pdf (fpdf2, heading and a ruled step table,
times in minutes, predecessors in an After column).
The Markdown table (cfk8) and the numbered plain-text instruction (had2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PHM3_PARAS = [
    "Clamp pump housing: clamp the pump housing in the assembly fixture, volute side up. "
    "Tool: assembly fixture. Part: 1 pump housing p12214 (base).",
    "Press shaft bushings: press the two rubber shaft bushings into the housing bore. "
    "Tool: bushing press. Part: 2 shaft bushings p12217.",
    "Insert ceramic shaft: push the ceramic shaft through both bushings. "
    "Tool: shaft gauge. Part: 1 ceramic shaft p12215.",
    "Fit rotor magnet: slide the rotor magnet onto the ceramic shaft, vanes towards the volute. "
    "Tool: assembly fixture. Part: 1 rotor magnet p12216.",
    "Screw volute cover: put the volute cover over the rotor and drive in the three screws. "
    "Tool: torque driver. Part: 1 volute cover p12218, 3 M4 screws p12206.",
    "Spin test: power the pump head briefly and listen for rotor rattle. Tool: test power supply.",
]

QDV6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp valve block", "Clamp the valve block in the adapter nest", "adapter nest",
     "1 valve block p12219 (base)", "0.5", ""),
    ("2", "Fit port O-rings", "Roll an O-ring into the groove of each coupling port", "O-ring tool",
     "2 barb O-rings p12209", "1", "1"),
    ("3", "Insert shut-off taps", "Turn a tap plug into each cross bore of the block", "tap seating tool",
     "2 shut-off taps p12211", "1.5", "1"),
    ("4", "Snap release collars", "Snap a quick-release collar over each coupling port", "collar press",
     "2 release collars p12212", "1", "2"),
    ("5", "Fit tap levers", "Knock the tap levers onto the tap stems until they click", "rubber mallet",
     "2 tap levers p12213", "0.5", "3"),
    ("6", "Pressure test", "Pressurise the block with air and check ports and taps for leaks", "leak tester",
     "", "2", "4; 5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Canister filter pump head PHM3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the rotor magnet away from steel swarf.")
    for text in PHM3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind411"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: quick-disconnect valve QDV6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 34, 52, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in QDV6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "phm3-assembly.docx")
    make_pdf(DOCS / "qdv6-work-instruction.pdf")
