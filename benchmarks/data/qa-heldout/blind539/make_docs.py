"""Generate the Word and Excel documents of the blind539 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hll3-assembly.docx (python-docx: heading, a note, numbered paragraphs with After fields, no times)
and docs/sba4-routing.xlsx (openpyxl: title and note rows, a routing table with op codes 10-80, times in
seconds, a Total row). The Markdown table (sll7) and the numbered text file (mta6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HLL3_PARAS = [
    "Clamp latch frame: clamp the stainless latch frame in the latch fixture. Tool: latch fixture. "
    "Part: 1 latch frame p14328 (base).",
    "Press pivot pin: press the hook pivot pin through both frame bores. Tool: arbor press. "
    "Part: 1 pivot pin p14330. After: 1.",
    "Mount latch hooks: set the two latch hooks on the pivot pin, noses facing outwards. Tool: latch fixture. "
    "Part: 2 latch hooks p14329. After: 2.",
    "Hook torsion springs: hook one torsion spring behind each latch hook. Tool: spring hook. "
    "Part: 2 torsion springs p14331. After: 3.",
    "Fit release lever: place the release lever in the frame slot so that it rests on the pivot pin. "
    "Tool: lever gauge. Part: 1 release lever p14332. After: 2.",
    "Install microswitch: snap the lid microswitch into its holder next to the lever. Tool: ESD tweezers. "
    "Part: 1 microswitch p14326. After: 5.",
    "Fasten cover plate: put the cover plate on and drive in the two M3 screws. Tool: torque driver. "
    "Part: 1 cover plate p14333, 2 M3 screws p14320. After: 4, 6.",
    "Latch check: close a test lid, check that both hooks engage and that the switch closes. "
    "Tool: multimeter. After: 7.",
]

SBA4_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
SBA4_ROWS = [
    (10, "Load adapter body", "Place the adapter body in the adapter nest, cavities up.", "adapter nest",
     "1 adapter body p14334 (base)", 15, ""),
    (20, "Press tube sleeves", "Press the four tube sleeves into the body cavities.", "arbor press",
     "4 tube sleeves p14335", 60, "10"),
    (30, "Deburr sleeve rims", "Deburr the rim of every sleeve.", "deburring tool", "", 40, "20"),
    (40, "Bond cushion pad", "Dose adhesive and bond the rubber cushion pad to the adapter base.",
     "adhesive dispenser", "1 rubber cushion p14336", 75, "10"),
    (50, "Cure adhesive", "Cure the cushion bond in the curing oven.", "curing oven", "", 300, "40"),
    (60, "Screw lifting bail", "Fit the lifting bail across the top and drive in the two M4 screws.",
     "torque driver", "1 lifting bail p14337; 2 M4 screws p14338", 45, "30; 50"),
    (70, "Tube fit check", "Try a 15 ml reference tube in each sleeve with the go/no-go gauge.",
     "go/no-go gauge", "", 50, "60"),
    (80, "Balance weighing", "Weigh the adapter and stamp its weight class on the rim.", "precision balance",
     "", 35, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Dual-hook lid latch HLL3 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the pivot pin lightly before pressing.")
    for text in HLL3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind539"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SBA4"
    ws["A1"] = "Routing sheet — swing-bucket adapter SBA4"
    ws["A2"] = "Note: torque the M4 screws to 1.2 N·m."
    ws.append([])
    ws.append(list(SBA4_HEADER))
    for row in SBA4_ROWS:
        ws.append(list(row))
    ws.append(["", "Total", "", "", "", sum(r[5] for r in SBA4_ROWS), ""])
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hll3-assembly.docx")
    make_xlsx(DOCS / "sba4-routing.xlsx")
