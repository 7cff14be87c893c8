"""Generate the Word and Excel documents of the blind465 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbl26-routing.xlsx (openpyxl, a title row above a step table with op codes 10-80,
times in seconds, Preceding ops column) and docs/htg62-assembly.docx (python-docx, heading, a note
and numbered paragraphs without After: fields, so the steps follow document order).
The Markdown table (ttg48) and the numbered plain-text document (rbl19) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBL26_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load lever body", "Place the lever body in the lever nest.", "lever nest",
     "1 lever body p13107 (base)", 15, ""),
    (20, "Insert piston seals", "Roll both piston seals onto the master cylinder piston.", "seal cone",
     "2 piston seals p13109; 1 master cylinder piston p13108", 60, "10"),
    (30, "Press piston", "Press the sealed piston into the cylinder bore of the body.", "arbor press",
     "", 35, "20"),
    (40, "Mount lever blade", "Set the lever blade into the body and push the pivot bolt through.", "torque driver",
     "1 lever blade p13112; 1 pivot bolt p13113", 40, "10"),
    (50, "Fit handlebar clamp", "Fit the clamp half and pre-set both clamp screws.", "torque driver",
     "2 M4 clamp screws p13105", 30, "10"),
    (60, "Fill and bleed", "Fill mineral oil into the reservoir and bleed the circuit until no bubbles rise.",
     "bleed kit", "1 mineral oil p13111", 180, "30; 40"),
    (70, "Fit reservoir cap", "Screw the reservoir cap onto the reservoir.", "torque driver",
     "1 reservoir cap p13110", 25, "60"),
    (80, "Pressure test", "Pull the lever hard and check that the circuit holds pressure.", "pressure tester",
     "", 90, "50; 70"),
]

HTG62_PARAS = [
    "Seat throttle cam: place the throttle cam into the half-twist housing. Tool: cam fixture. "
    "Part: 1 half-twist housing p13117 (base), 1 throttle cam p13118. Time: 30 s.",
    "Fit magnet ring: push the magnet ring onto the hub of the throttle cam. Tool: arbor press. "
    "Part: 1 magnet ring p13102. Time: 40 s.",
    "Set return spring: hook the return spring onto the cam peg. Tool: spring hook. "
    "Part: 1 return spring p13103. Time: 1 min.",
    "Slide on grip sleeve: slide the rubber grip sleeve over the cam. Tool: grip press. "
    "Part: 1 rubber grip sleeve p13104. Time: 45 s.",
    "Press end cap: press the end cap into the open end of the grip. Tool: grip press. "
    "Part: 1 end cap p13119. Time: 20 s.",
    "Travel test: turn the grip through its travel and check that it springs back to idle. Tool: throttle tester. "
    "Time: 1.5 min.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "HBL26"
    ws.append(["Assembly routing: e-scooter hydraulic brake lever HBL26"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in HBL26_ROWS:
        ws.append(list(row))
    for c in ws[3]:
        c.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("E-scooter half-twist throttle grip HTG62 — assembly instruction", level=1)
    doc.add_paragraph("Note: left-hand grip, check the cam orientation mark before seating.")
    for text in HTG62_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind465"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hbl26-routing.xlsx")
    make_docx(DOCS / "htg62-assembly.docx")
