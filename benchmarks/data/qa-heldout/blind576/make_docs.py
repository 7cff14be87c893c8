"""Generate the Word and Excel documents of the blind576 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qcn6-assembly.docx (python-docx: heading, a note paragraph, Word-numbered paragraphs with
Tool: / Part: / After:, no times) and docs/tfm8-routing.xlsx (openpyxl: title row, note row, a step table
with op codes 10-70, "Std. time (min)" as numbers and "Preceding ops").
The Markdown table (ggn3) and the prose text (tfu2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QCN6_PARAS = [
    "Clamp adapter body: clamp the quick-change adapter in the nozzle holding fixture. "
    "Tool: nozzle holding fixture. Part: 1 quick-change adapter p14955 (base).",
    "Drop in check ball: drop the check ball into the adapter bore. Tool: ball tweezers. "
    "Part: 1 check ball p14941. After: 1.",
    "Press valve seat: press the valve seat ring over the check ball until it bottoms. Tool: arbor press. "
    "Part: 1 valve seat ring p14956. After: 2.",
    "Fit bayonet ring: snap the bayonet lock ring into the groove of the adapter collar. Tool: circlip pliers. "
    "Part: 1 bayonet lock ring p14957. After: 1.",
    "Apply thread sealant: dab thread sealant on the adapter thread. Tool: sealant dispenser. "
    "Part: 1 thread sealant p14943. After: 3, 4.",
    "Screw nozzle tip: screw the nozzle tip onto the adapter and tighten it. Tool: nozzle socket wrench. "
    "Part: 1 nozzle tip p14944. After: 5.",
    "Fit silicone boot: stretch the silicone boot over the adapter and the tip. Tool: boot spreader. "
    "Part: 1 silicone boot p14946. After: 6.",
    "Bayonet lock check: twist the finished nozzle onto a gauge barrel and check that it locks. "
    "Tool: bayonet check gauge. After: 7.",
]

TFM8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Mount feed housing", "Place the feed housing in the feed assembly fixture.", "feed assembly fixture",
     "1 feed housing p14947 (base)", 0.5, ""),
    (20, "Fit trigger lever", "Set the trigger lever into its slot in the housing.", "trigger alignment gauge",
     "1 trigger lever p14948", 1, "10"),
    (30, "Press pivot pin", "Press the pivot pin through the housing and the trigger lever.", "arbor press",
     "1 pivot pin p14949", 0.5, "20"),
    (40, "Install feed pawl", "Put the feed pawl and its pawl spring on the pawl post.", "spring hook",
     "1 feed pawl p14950; 1 pawl spring p14951", 1.5, "10"),
    (50, "Hook return spring", "Hook the trigger return spring between the trigger lever and the housing.",
     "spring hook", "1 trigger return spring p14952", 1, "30; 40"),
    (60, "Close housing", "Lay the housing cover on and drive in the four housing screws.", "electric screwdriver",
     "1 housing cover p14954; 4 housing screws p14953", 2, "50"),
    (70, "Feed stroke test", "Pull the trigger through its full stroke and measure the stick advance.",
     "stroke test gauge", "", 1, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Quick-change nozzle QCN6 — assembly instruction", level=1)
    doc.add_paragraph("Note: let the adapters cool to room temperature before handling.")
    for text in QCN6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind576"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Trigger feed mechanism TFM8"
    ws["A1"].font = Font(bold=True, size=14)
    ws.merge_cells("A1:G1")
    ws["A2"] = "Feed cell 3, routing sheet rev. B."
    for r, row in enumerate(TFM8_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 24, 44, 16, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "qcn6-assembly.docx")
    make_xlsx(DOCS / "tfm8-routing.xlsx")
