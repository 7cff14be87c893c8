"""Generate the Word and Excel documents of the blind490 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mcp6-assembly.docx (python-docx, heading, a note and Word-numbered paragraphs, no times) and
docs/tej8-routing.xlsx (openpyxl, one sheet, title lines above a routing table with op codes, times in seconds).
The Markdown table (ppl4) and the numbered plain-text document (ete3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MCP6_PARAS = [
    "Mount plunger block: clamp the plunger block in the block fixture. Tool: block fixture. "
    "Part: 1 plunger block p13526 (base).",
    "Grease bores: apply PTFE grease inside the eight piston bores. Tool: grease dispenser. "
    "Part: 1 PTFE grease p13521. After: 1.",
    "Insert pistons: insert one piston into each greased bore. Tool: piston tweezers. "
    "Part: 8 pistons p13527. After: 2.",
    "Fit piston seals: roll a piston seal onto each piston. Tool: seal cone. "
    "Part: 8 piston seals p13522. After: 3.",
    "Insert return springs: drop a return spring into each spring pocket of the block. Tool: spring guide. "
    "Part: 8 return springs p13523. After: 1.",
    "Press top plate: press the top plate over the pistons and springs. Tool: arbor press. "
    "Part: 1 top plate p13529. After: 4, 5.",
    "Screw top plate: drive in the four plate screws. Tool: torque screwdriver. "
    "Part: 4 M2 screws p13530. After: 6.",
    "Check piston travel: measure the travel of every piston with the gauge. Tool: travel gauge. After: 7.",
]

TEJ8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load ejector frame", "Place the ejector frame in the frame nest.", "frame nest",
     "1 ejector frame p13531 (base)", 15, None),
    (20, "Insert ejector bar", "Slide the ejector bar into the frame guides.", "bar pusher",
     "1 ejector bar p13532", 30, "10"),
    (30, "Fit ejector springs", "Set the two ejector springs into the spring pockets.", "spring guide",
     "2 ejector springs p13533", 40, "10"),
    (40, "Mount ejector button", "Set the ejector button on the bar and press the button pin through both.",
     "pin press", "1 ejector button p13534; 1 button pin p13535", 50, "20; 30"),
    (50, "Fit ejector cover", "Put the ejector cover on the frame and drive in the two screws.",
     "torque screwdriver", "1 ejector cover p13536; 2 M2 screws p13530", 45, "40"),
    (60, "Clip release lever", "Snap the release lever onto the hinge of the frame.", "snap fixture",
     "1 release lever p13537", 20, "40"),
    (70, "Ejection force test", "Press the button on the force gauge and record the ejection force.",
     "force gauge", None, 90, "50; 60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Multichannel plunger block MCP6 — assembly instruction", level=1)
    doc.add_paragraph("Note: eight-channel block; keep the pistons in their tray until step 3.")
    for text in MCP6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind490"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: multichannel tip ejector TEJ8"])
    ws.append(["Line 3, station group E. Times are standard times in seconds."])
    ws.append([])
    for row in TEJ8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind490"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mcp6-assembly.docx")
    make_xlsx(DOCS / "tej8-routing.xlsx")
