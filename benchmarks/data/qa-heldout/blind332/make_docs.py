"""Generate the Word and Excel documents of the blind332 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/spr7-assembly.docx (python-docx, heading, a note and numbered paragraphs with After:, no times) and
docs/tra5-routing.xlsx (openpyxl, a title row and a step table with op codes 10-70, times in seconds).
The Markdown table (pkc3) and the prose plain-text document (pru6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPR7_PARAS = [
    "Mount roller core: clamp the roller core in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 roller core p10891 (base).",
    "Press torque limiter: press the torque limiter into the core bore. Tool: arbor press. "
    "Part: 1 torque limiter p10892. After: 1.",
    "Stretch separation tire: pull the separation tire over the core. Tool: tire expander. "
    "Part: 1 separation tire p10893. After: 1.",
    "Insert retard shaft: push the retard shaft through the torque limiter. Tool: shaft guide. "
    "Part: 1 retard shaft p10894. After: 2.",
    "Secure E-rings: snap an E-ring onto each end of the retard shaft. Tool: E-ring applicator. "
    "Part: 2 E-rings p10885. After: 3, 4.",
    "Check limiter torque: turn the roller against the limiter and read the breakaway torque. "
    "Tool: torque tester. After: 5.",
]

TRA5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load roller shaft", "Put the roller shaft in the shaft nest, D-flat up.", "shaft nest",
     "1 roller shaft p10886 (base)", 15, None),
    (20, "Press on roller tires", "Press the two rubber tires onto the roller hubs.", "tire press",
     "2 rubber roller tires p10887", 50, "10"),
    (30, "Press shaft bushings", "Press a bushing onto each end of the shaft.", "arbor press",
     "2 shaft bushings p10888", 30, "10"),
    (40, "Mount drive gear", "Slide the drive gear onto the D-flat and lock it with an E-ring.", "E-ring applicator",
     "1 drive gear p10889; 1 E-ring p10885", 20, "30"),
    (50, "Grind tire surface", "Grind both tires to the finished diameter.", "cylindrical grinder",
     None, 90, "20"),
    (60, "Check runout", "Measure the runout of both tires against the bushings.", "dial indicator",
     None, 40, "40; 50"),
    (70, "Bag roller", "Put the roller in an ESD bag and heat-seal the bag.", "bag sealer",
     "1 ESD bag p10890", 15, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Separation roller SPR7 — assembly instruction", level=1)
    doc.add_paragraph("Note: hold the separation tire by its edges only; skin oil lowers its friction.")
    for text in SPR7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind332"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Paper tray feed roller TRA5"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(TRA5_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 58, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "spr7-assembly.docx")
    make_xlsx(DOCS / "tra5-routing.xlsx")
