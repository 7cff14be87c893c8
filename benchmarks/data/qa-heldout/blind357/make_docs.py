"""Generate the Word and PDF documents of the blind357 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rsg2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/ssu6-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (sgl4) and the prose text (spk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RSG2_PARAS = [
    "Mount rack housing: clamp the rack housing in the housing fixture, pinion neck up. Tool: housing fixture. "
    "Part: 1 rack housing p11308 (base).",
    "Insert steering rack: push the steering rack through the housing tube. Tool: soft-face mallet. "
    "Part: 1 steering rack p11309. After: 1.",
    "Drive in pinion seal: drive the pinion seal into the housing neck until it bottoms. Tool: seal driver. "
    "Part: 1 pinion seal p11310. After: 1.",
    "Install rack pinion: insert the pinion through the seal and mesh it with the rack teeth. Tool: alignment gauge. "
    "Part: 1 rack pinion p11311. After: 2, 3.",
    "Grease rack: grease the rack teeth through the housing grease nipple. Tool: grease gun. "
    "Part: 1 lithium grease p11306. After: 4.",
    "Fit tie rod ends: screw both tie rod ends onto the rack and tighten the jam nuts. Tool: torque wrench. "
    "Part: 2 tie rod ends p11312. After: 5.",
    "Bolt mounting bracket: bolt the mounting bracket to the housing with the two flange bolts. Tool: torque wrench. "
    "Part: 1 mounting bracket p11313, 2 M8 flange bolts p11305. After: 5.",
    "Check rack travel: steer from lock to lock and measure the rack travel. Tool: travel gauge. After: 6, 7.",
]

SSU6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Load spring base", "Place the seat spring base plate in the spring fixture", "spring fixture",
     "1 spring base plate p11314 (base)", "0.5", ""),
    ("2", "Set coil spring", "Set the main coil spring over the base spigot", "spring compressor",
     "1 coil spring p11315", "1", "1"),
    ("3", "Press bump stop", "Press the rubber bump stop onto the centre spigot", "arbor press",
     "1 bump stop p11316", "0.5", "1"),
    ("4", "Fit spring cap", "Compress the spring, set the spring cap and snap in the retaining clip",
     "spring compressor", "1 spring cap p11317; 1 retaining clip p11318", "1.5", "2; 3"),
    ("5", "Bolt seat bracket", "Bolt the spring unit to the seat bracket with two flange bolts", "torque wrench",
     "2 M8 flange bolts p11305", "1", "4"),
    ("6", "Load test", "Load the seat spring to 120 kg and measure the deflection", "load tester", "", "2", "5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rack steering gear RSG2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the rack teeth free of chips and dirt.")
    for text in RSG2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind357"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: seat suspension spring SSU6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 86, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SSU6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rsg2-assembly.docx")
    make_pdf(DOCS / "ssu6-work-instruction.pdf")
