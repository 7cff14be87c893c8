"""Generate the Word and Excel documents of the blind513 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tdv8-routing.xlsx (openpyxl, one sheet with a title row and a step table, times in seconds,
predecessors in an After column) and docs/pdv6-assembly.docx (python-docx, heading and numbered
paragraphs, no times, no predecessors: document order).
The Markdown table (kfa3) and the numbered plain text (lam5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TDV8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load valve housing", "Place the brass valve housing in the valve fixture", "valve fixture",
     "1 valve housing p13910 (base)", 15, ""),
    (2, "Insert diverter spool", "Slide the diverter spool into the housing bore", "spool guide",
     "1 diverter spool p13911", 35, "1"),
    (3, "Fit spool O-rings", "Roll the two O-rings onto the spool grooves", "O-ring cone",
     "2 O-rings 18x2 p13905", 45, "2"),
    (4, "Press seat insert", "Press the ceramic seat insert into the outlet port", "arbor press",
     "1 ceramic seat insert p13912", 30, "1"),
    (5, "Install return spring", "Set the return spring over the end of the spool", "spring hook",
     "1 return spring p13913", 20, "3"),
    (6, "Screw bonnet", "Screw the bonnet onto the housing and tighten it", "torque wrench",
     "1 bonnet p13914", 50, "4; 5"),
    (7, "Attach handle lever", "Push the handle lever onto the spindle and drive in the screw", "screwdriver",
     "1 handle lever p13915; 1 M4 screw p13916", 25, "6"),
    (8, "Leak test", "Pressurise each outlet to 6 bar and check for leaks", "leak test bench", "", 90, "7"),
]

PDV6_PARAS = [
    "Clamp spray head: clamp the spray head shell in the nest fixture. Tool: nest fixture. "
    "Part: 1 spray head shell p13917 (base).",
    "Insert diverter button: push the diverter button into the side opening of the shell. Tool: button pliers. "
    "Part: 1 diverter button p13918.",
    "Fit O-ring: seat the O-ring on the hose connector. Tool: O-ring cone. Part: 1 O-ring 18x2 p13905.",
    "Screw hose connector: thread the hose connector into the back of the shell and tighten it. "
    "Tool: torque wrench. Part: 1 hose connector p13919.",
    "Insert mesh screen: drop one mesh screen into the outlet of the shell. Tool: tweezers. "
    "Part: 1 mesh screen p13902.",
    "Spray test: run water through the head and switch the button both ways to check both spray modes. "
    "Tool: flow test rig.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TDV8"
    ws.append(["Routing sheet: three-way diverter valve TDV8"])
    ws.append([])
    for row in TDV8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pull-down spray diverter PDV6 — assembly instruction", level=1)
    doc.add_paragraph("Note: check each O-ring for cuts before fitting.")
    for text in PDV6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind513"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tdv8-routing.xlsx")
    make_docx(DOCS / "pdv6-assembly.docx")
