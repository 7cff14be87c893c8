"""Generate the Word and Excel documents of the blind454 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rbp6-assembly.docx (python-docx: heading, a note, numbered work-instruction paragraphs
with After:, no times) and docs/bpl9-routing.xlsx (openpyxl: title rows and a routing table with
op codes 10-70, times in seconds, Predecessors). The Markdown table (fwf3) and the prose plain
text (rwf7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RBP6_PARAS = [
    "Mount pedal housing: clamp the pedal housing in the pedal fixture. Tool: pedal fixture. "
    "Part: 1 pedal housing p12930 (base).",
    "Hook return spring: hook the return spring onto the housing post. Tool: spring hook. "
    "Part: 1 return spring p12931. After: 1.",
    "Fit pedal lever: tap the pedal lever into the housing slot. Tool: rubber mallet. "
    "Part: 1 pedal lever p12932. After: 1.",
    "Press pivot pin: press the pivot pin through the housing and the pedal lever. Tool: arbor press. "
    "Part: 1 pivot pin p12933. After: 2, 3.",
    "Attach brake cam: fit the brake cam on the pivot pin end and tighten the two lock nuts. Tool: hex key. "
    "Part: 1 brake cam p12934, 2 lock nuts p12926. After: 4.",
    "Insert lock spring: set the lock spring behind the lever catch. Tool: spring hook. "
    "Part: 1 lock spring p12928. After: 3.",
    "Snap pedal cover: snap the pedal cover over the housing. Tool: pedal fixture. "
    "Part: 1 pedal cover p12935. After: 5, 6.",
    "Function check: press the pedal ten times and check that the cam locks and releases. "
    "Tool: brake test stand. After: 7.",
]

BPL9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
BPL9_ROWS = [
    (10, "Place linkage bar", "Lay the linkage bar in the linkage jig.", "linkage jig",
     "1 linkage bar p12936 (base)", 15, None),
    (20, "Press end bushings", "Press an axle bushing into each bar end.", "arbor press",
     "2 axle bushings p12922", 50, "10"),
    (30, "Crimp cable barrels", "Crimp the two cable barrels onto the bar tabs.", "cable pliers",
     "2 cable barrels p12937", 40, "10"),
    (40, "Rivet pivot pin", "Rivet the pivot pin to the bar centre with four rivets.", "riveting tool",
     "1 pivot pin p12933; 4 rivets p12929", 75, "20"),
    (50, "Tighten cable clamps", "Tighten the clamp nuts over both cable barrels.", "hex key",
     "2 lock nuts p12926", 30, "30; 40"),
    (60, "Grease pivots", "Grease both bushings and the pivot pin.", "grease gun", None, 25, "50"),
    (70, "Brake force test", "Pull the linkage on the test stand and read the holding force.", "brake test stand",
     None, 90, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stroller parking brake pedal RBP6 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the pivot pin bore before the shift starts.")
    for text in RBP6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind454"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "BPL9 routing"
    ws.append(["Routing sheet: stroller brake linkage BPL9"])
    ws.append(["Brake cell, station 4."])
    ws.append([])
    ws.append(list(BPL9_HEADER))
    for row in BPL9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rbp6-assembly.docx")
    make_xlsx(DOCS / "bpl9-routing.xlsx")
