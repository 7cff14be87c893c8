"""Generate the Word and PDF documents of the blind195 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hrs2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no After
lines: the steps run in document order) and docs/acv6-work-instruction.pdf (fpdf2, heading and a
ruled step table, times in minutes). The Markdown table (shf4) and the CSV routing sheet (exv8)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HRS2_PARAS = [
    "Clamp swivel body: clamp the swivel body in the bench vice. Tool: bench vice. "
    "Part: 1 swivel body p7365 (base).",
    "Grease bore: apply a thin film of grease to the bore. Tool: grease gun. Part: 1 swivel grease p7366.",
    "Fit shaft seals: push both shaft seals into the bore grooves. Tool: seal installer. "
    "Part: 2 shaft seals p7367.",
    "Insert hollow shaft: press the hollow shaft through the seals. Tool: arbor press. "
    "Part: 1 hollow shaft p7368.",
    "Fit circlip: snap the circlip into the groove at the shaft end. Tool: circlip pliers. "
    "Part: 1 circlip p7369.",
    "Screw in inlet nipple: screw the inlet nipple into the body with its seal. Tool: pipe wrench. "
    "Part: 1 inlet nipple p7370, 1 PTFE seal p7344.",
    "Rotation test: turn the shaft and check the breakaway torque. Tool: torque gauge.",
]

ACV6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp valve body", "Clamp the alarm valve body in the body fixture", "body fixture",
     "1 alarm valve body p7372 (base)", "1", ""),
    ("2", "Press seat ring", "Press the clapper seat ring into the body", "arbor press",
     "1 seat ring p7373", "1.5", "1"),
    ("3", "Hang clapper", "Hang the clapper on its hinge pin and drive the pin home", "pin driver",
     "1 clapper p7374; 1 hinge pin p7375", "2", "2"),
    ("4", "Fit drain valve", "Screw the drain valve into the lower port", "pipe wrench",
     "1 drain valve p7376", "0.5", "1"),
    ("5", "Screw trim plugs", "Screw the trim plugs into the unused trim ports", "pipe wrench",
     "2 trim plugs p7377", "0.5", "4"),
    ("6", "Close cover plate", "Set the cover plate and tighten the cover bolts crosswise", "torque driver",
     "1 cover plate p7378; 6 cover bolts p7379", "2.5", "3; 5"),
    ("7", "Hydrostatic test", "Pressurise the valve and check the clapper seat for leaks",
     "hydrostatic test rig", "", "3", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hose reel swivel HRS2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the seals free of dirt; work on a clean mat.")
    for text in HRS2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind195"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: alarm check valve ACV6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in ACV6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hrs2-assembly.docx")
    make_pdf(DOCS / "acv6-work-instruction.pdf")
