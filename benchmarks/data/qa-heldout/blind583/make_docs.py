"""Generate the Excel and Word documents of the blind583 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsl9-routing.xlsx (openpyxl, title and note rows above a routing table, op codes 10-70,
times in seconds, predecessor op codes) and docs/bla2-assembly.docx (python-docx, heading, a note
paragraph and Word-numbered step paragraphs, no times). The Markdown table (gst6) and the prose
text (pbk4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSL9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
TSL9_ROWS = [
    (10, "Load grip shell", "Place the grip shell in the grip fixture, trigger slot up.", "grip fixture",
     "1 grip shell p15066 (base)", 20, ""),
    (20, "Insert trigger latch", "Push the trigger latch into the slot in the grip head.", "latch press",
     "1 trigger latch p15067", 30, "10"),
    (30, "Fit return spring", "Hook the return spring behind the trigger latch.", "spring hook",
     "1 return spring p15068", 25, "20"),
    (40, "Rivet loop clip", "Fold the loop webbing around the loop clip and set the two rivets.", "rivet press",
     "1 loop clip p15069; 1 loop webbing p15070; 2 hollow rivets p15064", 45, "10"),
    (50, "Clip loop into grip", "Snap the loop clip into the trigger latch until it clicks.", "grip fixture",
     "", 15, "30; 40"),
    (60, "Press end cap", "Press the end cap onto the top of the grip.", "latch press",
     "1 end cap p15071", 20, "50"),
    (70, "Release test", "Push the trigger ten times and check that the loop comes out every time.", "release gauge",
     "", 60, "60"),
]

BLA2_PARAS = [
    "Clamp pole tip: clamp the pole tip section in the tip vise. Tool: tip vise. "
    "Part: 1 pole tip section p15072 (base).",
    "Press lock collar: press the lock collar over the tip until it stops. Tool: collar press. "
    "Part: 1 lock collar p15073. After: 1.",
    "Insert detent balls: put one detent ball into each of the two collar holes. Tool: ball tweezers. "
    "Part: 2 detent balls p15074. After: 2.",
    "Fit snow basket: push the snow basket onto the tip as far as the collar. Tool: basket mandrel. "
    "Part: 1 snow basket p15075. After: 1.",
    "Twist lock ring: turn the lock ring over the collar until it clicks. Tool: ring wrench. "
    "Part: 1 lock ring p15076. After: 3, 4.",
    "Pull-off test: pull the basket with 150 N and check that it stays locked. Tool: pull tester. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TSL9 routing"
    ws.append(["Routing sheet: trigger strap TSL9"])
    ws.append(["Racing pole strap with trigger release. Line 4."])
    ws.append([])
    ws.append(list(TSL9_HEADER))
    for row in TSL9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 60, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Basket lock BLA2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the detent balls in the magnetic tray.")
    for text in BLA2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind583"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tsl9-routing.xlsx")
    make_docx(DOCS / "bla2-assembly.docx")
