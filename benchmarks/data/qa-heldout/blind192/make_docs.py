"""Generate the Word and PDF documents of the blind192 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/xbc5-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/xmb2-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes, no
predecessor column: the steps run in document order).
The Markdown table (xtc7) and the CSV routing sheet (xwf3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

XBC5_PARAS = [
    "Mount battery tray: clamp the battery compartment tray in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 battery tray p7260 (base).",
    "Insert spring contacts: press both spring contacts into the tray. Tool: contact pliers. "
    "Part: 2 spring contacts p7261. After: 1.",
    "Fit cell clip: snap the cell holding clip onto the tray. Tool: snap fixture. "
    "Part: 1 cell clip p7262. After: 1.",
    "Solder flex cable: solder the flex cable to the contact tabs. Tool: soldering iron. "
    "Part: 1 flex cable p7263. After: 2, 3.",
    "Insert lithium cell: place the lithium cell into the clip. Tool: cell gripper. "
    "Part: 1 lithium cell p7264. After: 4.",
    "Close battery lid: fit the battery lid and drive in the two self-tapping screws. Tool: torque driver. "
    "Part: 1 battery lid p7265, 2 self-tapping screws p7256. After: 5.",
    "Voltage check: measure the cell voltage at the flex connector. Tool: multimeter. After: 6.",
]

XMB2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    ("1", "Load base housing", "Place the meter base housing in the base fixture", "base fixture",
     "1 meter base housing p7270 (base)", "0.5"),
    ("2", "Press DIN rail clip", "Press the DIN rail clip into the rear slot", "arbor press",
     "1 DIN rail clip p7271", "1"),
    ("3", "Insert terminal block", "Push the terminal block into the base until it locks", "block inserter",
     "1 terminal block p7272", "1.5"),
    ("4", "Tighten terminal screws", "Drive the six terminal screws to 1.2 Nm", "torque driver",
     "6 terminal screws p7273", "2"),
    ("5", "Fit pressure vent", "Press the vent membrane into the side wall port", "vent press",
     "1 vent membrane p7274", "0.5"),
    ("6", "Apply rating label", "Stick the rating label on the base front", "label printer",
     "1 rating label p7245", "0.5"),
    ("7", "Insulation test", "Hi-pot test between the terminals and the housing", "hipot tester", "", "1"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Battery compartment XBC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: lithium cells are stored in the fire cabinet; take one tray at a time.")
    for text in XBC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind192"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: meter base housing XMB2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 90, 34, 62, 18), text_align="LEFT", first_row_as_headings=True) as table:
        for row in XMB2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "xbc5-assembly.docx")
    make_pdf(DOCS / "xmb2-work-instruction.pdf")
