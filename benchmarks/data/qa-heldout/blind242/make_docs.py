"""Generate the Word and PDF documents of the blind242 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mda5-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/rcd3-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (fsd9) and the CSV routing sheet (vdm8) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MDA5_PARAS = [
    "Place housing base: set the actuator housing base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 housing base p1994 (base).",
    "Insert motor: push the brushless motor into the motor pocket of the housing. Tool: motor gripper. "
    "Part: 1 brushless motor p1995.",
    "Fit gear train: stack the gear train onto the motor pinion. Tool: gear gauge. "
    "Part: 1 gear train p1996.",
    "Wind return spring: wind the return spring and hook it into the spring cup. Tool: spring winder. "
    "Part: 1 return spring p1997.",
    "Close housing: fold the hinged lid down and drive in the two lid screws. Tool: torque driver. "
    "Part: 2 M5 screws p1991.",
    "Stroke test: run the actuator through the full 90 degree stroke and check the spring return. "
    "Tool: stroke test bench.",
]

RCD3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp spigot body", "Clamp the spigot body in the spigot clamp", "spigot clamp",
     "1 spigot body p1998 (base)", "0.5", ""),
    ("2", "Press blade bearings", "Press the two blade bearings into the spigot wall", "bushing press",
     "2 blade bearings p1987", "1", "1"),
    ("3", "Rivet blade stop", "Rivet the blade stop to the inner wall of the spigot", "rivet gun",
     "2 blind rivets p1990", "1", "1"),
    ("4", "Insert damper blade", "Slide the round damper blade and its shaft through the bearings", "blade gauge",
     "1 round damper blade p1988", "1.5", "2"),
    ("5", "Fit shaft seal", "Push the lip seal over the shaft end", "seal pusher",
     "1 shaft lip seal p1999", "0.5", "4"),
    ("6", "Set blade position", "Turn the blade against the stop and lock the position", "blade gauge",
     "", "1", "3; 5"),
    ("7", "Leak test", "Pressurise the spigot and measure the leakage past the closed blade", "leak test rig",
     "", "2.5", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Spring-return damper actuator MDA5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the motor leads clear of the gear train.")
    for text in MDA5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind242"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: round control damper RCD3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in RCD3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mda5-assembly.docx")
    make_pdf(DOCS / "rcd3-work-instruction.pdf")
