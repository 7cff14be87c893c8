"""Generate the Word and PDF documents of the blind31 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/vgz31-work-instruction.docx (python-docx: a heading, a note and numbered paragraphs
with Tool/Part/Time fields, times mixed in s and min, no predecessors: document order) and
docs/tsm31-assembly.pdf (fpdf2: a heading and a ruled step table with a Predecessors column and
no time column). The Markdown table and the CSV routing sheet in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VGZ31_PARAS = [
    "Mount gripper frame: place the gripper frame in the assembly nest, flange side down. Tool: assembly nest. "
    "Part: 1 gripper frame p4140 (base). Time: 20 s.",
    "Fit vacuum ejector: bolt the compact vacuum ejector to the top of the frame. Tool: hex key. "
    "Part: 1 vacuum ejector p4141, 4 button head screws p4142. Time: 1 min.",
    "Install suction cups: screw the four cup holders into the frame arms and push a suction cup onto each. "
    "Part: 4 suction cups p4143, 4 cup holders p4144. Time: 1.5 min.",
    "Route vacuum hoses: cut the hoses to length and connect the ejector, the manifold and the cup holders. "
    "Tool: hose cutter. Part: 1 distribution manifold p4146, 2 vacuum hoses p4145. Time: 50 s.",
    "Attach pressure switch: screw the vacuum pressure switch into the manifold port. Tool: hex key. "
    "Part: 1 vacuum pressure switch p4147. Time: 40 s.",
    "Fit quick-change flange: bolt the tool-change flange to the frame for the robot wrist. Tool: hex key. "
    "Part: 1 tool-change flange p4148. Time: 35 s.",
    "Leak-down test: seal the cups on the test plate, build up vacuum and check the decay over one minute. "
    "Tool: vacuum test rig. Time: 2 min.",
]

TSM31_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Predecessors"),
    ("1", "Set up sealing frame", "Place the welded sealing frame on the jig and level it", "frame jig",
     "1 sealing frame p4160 (base)", ""),
    ("2", "Mount heater plate", "Bolt the heater plate to the frame on four standoffs", "nut runner",
     "1 heater plate p4161; 4 standoffs p4162", "1"),
    ("3", "Fit heating cartridges", "Slide the two heating cartridges into the heater plate bores", "",
     "2 heating cartridges p4163", "2"),
    ("4", "Install thermocouple", "Insert the thermocouple into the sensing bore of the heater plate", "",
     "1 thermocouple p4164", "2"),
    ("5", "Mount lift cylinder", "Bolt the bracket and the pneumatic lift cylinder under the frame", "nut runner",
     "1 pneumatic lift cylinder p4165; 1 cylinder bracket p4166", "1"),
    ("6", "Attach sealing head", "Couple the sealing head to the cylinder rod under the heater plate", "",
     "1 sealing head p4167", "3, 4, 5"),
    ("7", "Fit film cutter blade", "Set the cutter blade in the sealing head with the setting gauge",
     "blade setting gauge", "1 cutter blade p4168", "6"),
    ("8", "Install tray nest", "Drop the tray nest into the lower frame locators", "",
     "1 tray nest p4169", "1"),
    ("9", "Connect controller", "Crimp and plug the harness to the temperature controller and the cartridges",
     "crimping tool", "1 temperature controller p4170; 1 wiring harness p4112", "6, 8"),
    ("10", "Seal trial", "Seal ten trays with film and check seal width and cut", "", "", "7, 9"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Vacuum gripper VGZ31", level=1)
    doc.add_paragraph("Note: keep the suction cups free of grease.")
    for text in VGZ31_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind31"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Assembly process for tray sealer module TSM31", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 88, 32, 76, 24), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TSM31_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "vgz31-work-instruction.docx")
    make_pdf(DOCS / "tsm31-assembly.pdf")
