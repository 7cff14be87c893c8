"""Generate the Excel, Word and PDF documents of the blind561 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ccr8-routing.xlsx (openpyxl, routing sheet with op codes 10-80, times in seconds),
docs/rcj9-assembly.docx (python-docx, heading and numbered paragraphs, no times, no predecessors:
document order) and docs/hcc3-work-instruction.pdf (fpdf2, heading and a ruled step table, times
in minutes). The Markdown table (dcj62) in docs/ is written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CCR8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load collar housing", "Place the collar housing in the clutch nest, teeth up.", "clutch nest",
     "1 collar housing p14706 (base)", 15, ""),
    (20, "Insert detent balls", "Drop one detent ball into each of the eight pockets.", "ball feeder",
     "8 detent balls p14707", 35, "10"),
    (30, "Fit detent springs", "Set a detent spring behind every ball.", "spring hook",
     "8 detent springs p14708", 50, "20"),
    (40, "Press torque ring", "Press the torque ring into the collar bore.", "bearing press",
     "1 torque ring p14709", 25, "10"),
    (50, "Grease torque ring", "Brush grease over the ramps of the torque ring.", "grease brush",
     "1 lithium grease p14702", 20, "40"),
    (60, "Mount setting ring", "Put the setting ring over the springs and turn it to position 1.", "clutch nest",
     "1 setting ring p14710", 30, "30; 50"),
    (70, "Screw cover plate", "Fit the cover plate and drive in the three screws.", "torque driver",
     "1 cover plate p14711; 3 M3 screws p14712", 40, "60"),
    (80, "Clutch torque test", "Turn the collar through all settings and check the slip torque.", "torque tester",
     "", 60, "70"),
]

RCJ9_PARAS = [
    "Mount jaw carrier: clamp the jaw carrier in the jaw fixture. Tool: jaw fixture. "
    "Part: 1 jaw carrier p14713 (base).",
    "Slide in jaws: slide the three hardened jaws into the carrier slots. Tool: jaw tweezers. "
    "Part: 3 hardened jaws p14714.",
    "Fit ratchet pawl: set the ratchet pawl and its leaf spring into the carrier pocket. Tool: spring hook. "
    "Part: 1 ratchet pawl p14715, 1 leaf spring p14716.",
    "Snap retaining clip: push the retaining clip into the carrier groove until it clicks. Tool: circlip pliers. "
    "Part: 1 retaining clip p14717.",
    "Lubricate jaws: brush grease onto the jaw backs and the pawl teeth. Tool: grease brush. "
    "Part: 1 lithium grease p14702.",
    "Grip test: close the jaws on a gauge pin and check the ratchet holds at every click. Tool: dial indicator.",
]

HCC3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp ratchet housing", "Clamp the ratchet housing in the clutch nest", "clutch nest",
     "1 ratchet housing p14718 (base)", "0.5", ""),
    ("2", "Press thrust bearing", "Press the thrust bearing into the housing bore", "bearing press",
     "1 thrust bearing p14703", "1", "1"),
    ("3", "Insert hammer cam", "Set the hammer cam into the housing teeth", "cam gripper",
     "1 hammer cam p14719", "1.5", "1"),
    ("4", "Fit detent springs", "Hook the two detent springs into the cam notches", "spring hook",
     "2 detent springs p14708", "0.5", "3"),
    ("5", "Screw retainer", "Close the housing and drive in the two retainer screws", "torque driver",
     "2 M3 screws p14712", "1", "2; 4"),
    ("6", "Mode switch check", "Switch between drill and hammer mode and check each detent click",
     "torque tester", "", "2", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "clutch collar CCR8"
    ws.append(["Routing sheet — clutch collar CCR8"])
    ws.append([])
    for row in CCR8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 16, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ratchet chuck jaw set RCJ9 — assembly instruction", level=1)
    for text in RCJ9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind561"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: hammer clutch collar HCC3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 30, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in HCC3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ccr8-routing.xlsx")
    make_docx(DOCS / "rcj9-assembly.docx")
    make_pdf(DOCS / "hcc3-work-instruction.pdf")
