"""Generate the Word and Excel documents of the blind466 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pcp2-routing.xlsx (openpyxl, a title row above a routing table with op codes 10-80,
times in seconds, a Predecessors column) and docs/kpf8-assembly.docx (python-docx, a heading and
numbered paragraphs without times and without predecessors, so the steps follow document order).
The Markdown table (knp4) and the numbered plain-text instruction (dcb9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PCP2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load pan base", "Set the bread pan base upside down on the pan nest.", "pan nest",
     "1 pan base p13125 (base)", 15, ""),
    (20, "Press bushing", "Press the sintered bronze bushing into the boss of the pan base.", "arbor press",
     "1 sintered bushing p13126", 35, "10"),
    (30, "Insert shaft seal", "Push the silicone shaft seal into the recess on the inside of the boss.", "seal driver",
     "1 silicone shaft seal p13127", 25, "10"),
    (40, "Insert drive shaft", "Put both thrust washers on the drive shaft and pass it through seal and bushing "
     "from the pan side.", "shaft guide", "1 drive shaft p13128; 2 thrust washers p13129", 30, "20; 30"),
    (50, "Fit coupler", "Set the pan coupler on the shaft end under the pan and line up the cross hole.",
     "coupler jig", "1 pan coupler p13130", 20, "40"),
    (60, "Drive spring pin", "Drive the spring pin through the coupler and the shaft.", "pin punch",
     "1 spring pin p13122", 25, "50"),
    (70, "Snap circlip", "Snap the circlip into the shaft groove on the pan side.", "circlip pliers",
     "1 circlip p13131", 15, "40"),
    (80, "Spin and leak test", "Turn the coupler by hand, fill the pan with water and check the seal stays dry "
     "for two minutes.", "leak test stand", "", 150, "60; 70"),
]

KPF8_PARAS = [
    "Clamp paddle hub: clamp the paddle hub in the paddle fixture with the post facing up. "
    "Tool: paddle fixture. Part: 1 paddle hub p13132 (base).",
    "Set hinge spring: hook the torsion hinge spring over the hub post. Tool: spring hook. "
    "Part: 1 torsion hinge spring p13133.",
    "Place folding blade: lay the folding blade over the spring and line up the hinge bores. "
    "Tool: alignment pin. Part: 1 folding blade p13134.",
    "Press hinge pin: press the hinge pin through the hub and the blade. Tool: arbor press. "
    "Part: 1 hinge pin p13135.",
    "Fit scraper lip: clip the silicone scraper lip onto the edge of the folding blade. "
    "Tool: lip clip tool. Part: 1 silicone scraper lip p13123.",
    "Fold test: fold the blade open and shut twenty times and check that it springs back to its stop. "
    "Tool: fold counter.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PCP2"
    ws["A1"] = "Routing sheet: bread pan coupler PCP2"
    for r, row in enumerate(PCP2_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    for col, width in zip("ABCDEFG", (6, 20, 70, 16, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Folding kneading paddle KPF8 — assembly instruction", level=1)
    for text in KPF8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind466"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pcp2-routing.xlsx")
    make_docx(DOCS / "kpf8-assembly.docx")
