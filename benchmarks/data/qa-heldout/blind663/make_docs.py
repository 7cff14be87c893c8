"""Generate the Word and PDF documents of the blind663 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/gbu2-routing.pdf (fpdf2, title, a note line and a ruled routing table, op codes 10-80,
times in seconds under a "Std. time (s)" header, predecessor op codes) and docs/pbm6-assembly.docx
(python-docx, heading, a note paragraph and Word-numbered step paragraphs, no times).
The Markdown table (kbm5) and the prose text (qsb4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

GBU2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (s)", "Preceding ops"),
    ("10", "Load buckle frame", "Place the buckle frame in the frame nest, hinge side up", "frame nest",
     "1 buckle frame p16407 (base)", "15", ""),
    ("20", "Insert cam lever", "Set the cam lever into the bearing slots of the frame", "lever jig",
     "1 cam lever p16408", "30", "10"),
    ("30", "Drive hinge pin", "Drive the hinge pin through frame and cam lever", "pin punch",
     "1 hinge pin p16409", "35", "20"),
    ("40", "Fit tension spring", "Hook the tension spring between the lever nose and the frame", "spring pick",
     "1 tension spring p16410", "25", "10"),
    ("50", "Weld strap loop", "Weld the plastic strap loop onto the frame tail", "ultrasonic welder",
     "1 strap loop p16411", "50", "10"),
    ("60", "Snap lever cover", "Snap the lever cover onto the cam lever", "cover press",
     "1 lever cover p16412", "20", "30; 40"),
    ("70", "Rivet grip strap", "Pass the grip strap through the loop and set the two rivets", "rivet press",
     "1 grip strap p16413; 2 stainless rivets p16414", "40", "50; 60"),
    ("80", "Function check", "Cycle the lever ten times, then pull the strap on the tester", "pull tester",
     "", "60", "70"),
]

PBM6_PARAS = [
    "Clamp pole tip: clamp the carbide pole tip in the tip clamp. Tool: tip clamp. "
    "Part: 1 carbide pole tip p16400 (base).",
    "Press ferrule: press the aluminium ferrule onto the tip shank. Tool: arbor press. "
    "Part: 1 aluminium ferrule p16401. After: 1.",
    "Bond powder disc: coat the hub flange with contact adhesive and press the foam powder disc onto it. "
    "Tool: glue dispenser. Part: 1 basket hub p16402, 1 powder disc p16415, 1 contact adhesive p16416. After: 1.",
    "Seat hub on ferrule: push the hub with its disc over the ferrule until it clicks. Tool: hub pusher. After: 2, 3.",
    "Set retaining ring: snap the retaining ring into the ferrule groove. Tool: circlip pliers. "
    "Part: 1 retaining ring p16403. After: 4.",
    "Final inspection: check the disc for glue marks and the ring for full seating. Tool: inspection lamp. After: 5.",
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Routing sheet: grip strap buckle GBU2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Cam-lock buckle for adjustable pole straps. Line 2.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 36, 84, 30, 66, 20, 20), text_align="LEFT", first_row_as_headings=True) as table:
        for row in GBU2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Powder basket mount PBM6 — assembly instruction", level=1)
    doc.add_paragraph("Note: let the contact adhesive flash off for the time on the can before joining.")
    for text in PBM6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind663"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "gbu2-routing.pdf")
    make_docx(DOCS / "pbm6-assembly.docx")
