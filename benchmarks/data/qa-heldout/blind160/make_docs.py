"""Generate the Word and PDF documents of the blind160 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/vpm3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/bbl5-work-instruction.pdf (fpdf2, heading and a ruled
step table, times in minutes). The Markdown table (egh4) and the CSV routing sheet (swv8) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VPM3_PARAS = [
    "Place mount bracket: lay the pump mount bracket in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 pump mount bracket p9580 (base).",
    "Insert rubber dampers: push the four rubber dampers into the bracket holes. Tool: damper insertion tool. "
    "Part: 4 rubber dampers p9581.",
    "Seat vibration pump: set the vibration pump on the dampers, outlet up. Tool: assembly fixture. "
    "Part: 1 vibration pump p9582.",
    "Fasten pump clamp: fix the pump clamp over the pump body with two hex screws. Tool: torque wrench. "
    "Part: 1 pump clamp p9583, 2 M5 hex screws p9565.",
    "Connect inlet hose: push the inlet hose onto the pump inlet and crimp the hose clip. Tool: hose clip pliers. "
    "Part: 1 inlet hose p9584, 1 hose clip p9585.",
    "Screw outlet fitting: screw the outlet fitting into the pump with the sealing washer. "
    "Tool: open-end spanner 14 mm. Part: 1 outlet fitting p9586, 1 PTFE washer p9587.",
    "Vibration check: run the pump for ten seconds and measure the vibration on the bracket. Tool: vibration meter.",
]

BBL5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp boiler shell", "Clamp the boiler shell in the boiler cradle, flange up", "boiler cradle",
     "1 boiler shell p9590 (base)", "0.5", ""),
    ("2", "Fit heating element", "Insert the heating element with its gasket and tighten the flange nuts",
     "torque wrench", "1 heating element p9591; 1 element gasket p9592", "2", "1"),
    ("3", "Press lid gasket", "Press the lid gasket into the groove of the boiler lid", "gasket press",
     "1 boiler lid p9594; 1 lid gasket p9593", "1", "1"),
    ("4", "Bolt boiler lid", "Set the lid on the shell and tighten the six lid bolts crosswise", "torque wrench",
     "6 lid bolts p9595", "1.5", "2; 3"),
    ("5", "Fit safety valve", "Screw the safety valve into the lid with the sealing washer",
     "open-end spanner 14 mm", "1 safety valve p9596; 1 PTFE washer p9587", "1", "4"),
    ("6", "Mount thermostat", "Fix the thermostat on the lid boss with two screws", "screwdriver PH2",
     "1 thermostat p9597; 2 thermostat screws p9598", "0.5", "4"),
    ("7", "Pressure test", "Fill the boiler and hold 3 bar for the test time, check for leaks", "leak tester",
     "", "3", "5; 6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Vibration pump mount VPM3 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the damper hardness before the shift.")
    for text in VPM3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind160"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: brew boiler lid BBL5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BBL5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "vpm3-assembly.docx")
    make_pdf(DOCS / "bbl5-work-instruction.pdf")
