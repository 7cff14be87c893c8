"""Generate the Word and Excel documents of the blind681 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsh36-assembly.docx (python-docx: heading, a note line and numbered paragraphs, no times)
and docs/cwa17-routing.xlsx (openpyxl: title rows and an op-code step table, times in seconds).
The Markdown table (ssh52) and the numbered plain text (bwa23) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSH36_PARAS = [
    "Clamp hub housing: clamp the hub housing in the assembly fixture, spray outlet up. Tool: assembly fixture. "
    "Part: 1 hub housing p16706 (base).",
    "Press guide sleeve: press the guide sleeve into the housing bore until it is flush. Tool: arbor press. "
    "Part: 1 guide sleeve p16707. After: 1.",
    "Grease seal groove: brush a thin film of food-grade grease into the seal groove. Tool: grease brush. "
    "Part: 1 grease sachet p16708. After: 1.",
    "Seat O-ring: roll the O-ring into the greased groove. Tool: O-ring cone. "
    "Part: 1 EPDM O-ring p16704. After: 3.",
    "Insert telescopic tube: slide the telescopic tube through the guide sleeve and the O-ring. Tool: tube guide. "
    "Part: 1 telescopic tube p16709. After: 2, 4.",
    "Hook return spring: hook the return spring over the lower end of the tube. Tool: spring hook. "
    "Part: 1 return spring p16710. After: 5.",
    "Lock tube with circlip: set the circlip in the groove at the tube end. Tool: circlip pliers. "
    "Part: 1 circlip p16712. After: 6.",
    "Leak test: pressurise the hub and check that the tube extends without leaking at the O-ring. "
    "Tool: leak test rig. After: 7.",
]

CWA17_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load axle pin", "Put the stainless axle pin in the V-block.", "V-block fixture",
     "1 axle pin p16711 (base)", 15, None),
    (20, "Slide on spacer washers", "Slide one spacer washer onto each end of the pin.", "washer guide",
     "2 spacer washers p16714", 20, "10"),
    (30, "Clip holder bracket", "Clip the holder bracket onto the middle of the pin.", "snap fixture",
     "1 holder bracket p16715", 25, "10"),
    (40, "Press rack wheels", "Press the two rack wheels onto the pin ends against the washers.", "arbor press",
     "2 rack wheels p16713", 35, "20"),
    (50, "Fit end circlips", "Set a circlip in the groove at each pin end.", "circlip pliers",
     "2 circlips p16712", 30, "30; 40"),
    (60, "Spin check", "Spin each wheel by hand on the gauge and check it turns freely.", "spin gauge",
     None, 20, "50"),
    (70, "Bag axle", "Put the finished axle in a poly bag and seal it.", "bag sealer",
     "1 poly bag p16716", 15, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Telescopic spray arm hub TSH36 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the O-ring for cuts before fitting it.")
    for text in TSH36_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind681"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: cutlery rack wheel axle CWA17"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Line 4, upper rack sub-assembly"
    for r, row in enumerate(CWA17_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for c in range(1, 8):
        ws.cell(row=4, column=c).font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 58, 18, 28, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsh36-assembly.docx")
    make_xlsx(DOCS / "cwa17-routing.xlsx")
