"""Generate the Word and Excel documents of the blind376 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hwd2-assembly.docx (python-docx: a heading, a note paragraph and numbered work-instruction
paragraphs, no times and no predecessors, so the steps follow document order) and
docs/psq4-routing.xlsx (openpyxl: a title row, a note row, a blank row, then a step table with op codes
10-70, times in seconds, a Preceding ops column and a Total row).
The Markdown table (shd6) and the numbered plain-text instruction (pcr5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HWD2_PARAS = [
    "Clamp drum shell: clamp the drum shell in the drum fixture, base flange down. Tool: drum fixture. "
    "Part: 1 drum shell p11630 (base).",
    "Press needle bearing: press the needle bearing into the shell bore until it sits flush. Tool: bearing press. "
    "Part: 1 needle bearing p11631.",
    "Grease needle bearing: work winch grease into the needle bearing. Tool: grease brush. "
    "Part: 1 winch grease p11622.",
    "Fit pawls and springs: set the two drive pawls with their pawl springs into the pockets of the shell. "
    "Tool: pawl tweezers. Part: 2 drive pawls p11623, 2 pawl springs p11624.",
    "Mount gear ring: place the gear ring over the pawls and drive in the three countersunk screws. "
    "Tool: torque driver. Part: 1 gear ring p11632, 3 M5 countersunk screws p11626.",
    "Fit rope stripper: bolt the rope stripper arm to the stripper boss. Tool: hex key. "
    "Part: 1 rope stripper p11633.",
    "Screw on top cap: thread the top cap onto the drum and hand-tighten it. Tool: cap spanner. "
    "Part: 1 top cap p11634.",
    "Rotation check: turn the drum both ways and check that it runs free one way and locks the other. "
    "Tool: click-test stand.",
]

PSQ4_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PSQ4_ROWS = [
    (10, "Load cassette frame", "Place the cassette frame in the cassette nest, pockets up.", "cassette nest",
     "1 cassette frame p11627 (base)", 15, None),
    (20, "Insert pawl springs", "Drop a pawl spring into each of the four spring pockets.", "spring hook",
     "4 pawl springs p11624", 50, 10),
    (30, "Press pivot pins", "Press the four pawl pivot pins into the frame bores.", "pin press",
     "4 pawl pivot pins p11628", 35, 10),
    (40, "Place pawls", "Set a drive pawl on each pivot pin, tail resting on its spring.", "pawl tweezers",
     "4 drive pawls p11623", 40, "20; 30"),
    (50, "Apply grease", "Dab winch grease on each pawl pivot.", "grease brush", "1 winch grease p11622", 25, 40),
    (60, "Snap cover plate", "Snap the cover plate over the pawls until all four tabs lock.", "snap fixture",
     "1 cover plate p11629", 20, 50),
    (70, "Check spring preload", "Push each pawl flat with the gauge and read the spring force.",
     "spring force gauge", None, 45, 60),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Halyard winch drum HWD2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the gear ring.")
    for text in HWD2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind376"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PSQ4 routing"
    ws.append(["Routing sheet: pawl spring cassette PSQ4"])
    ws.append(["Cell 2, small-parts bench. Count the springs before closing the cassette."])
    ws.append([])
    ws.append(list(PSQ4_HEADER))
    for row in PSQ4_ROWS:
        ws.append(list(row))
    ws.append([None, "Total", None, None, None, sum(r[5] for r in PSQ4_ROWS), None])
    for col, width in zip("ABCDEFG", (6, 22, 62, 20, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hwd2-assembly.docx")
    make_xlsx(DOCS / "psq4-routing.xlsx")
