"""Generate the Excel and Word documents of the blind221 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/kts5-routing.xlsx (openpyxl, a title line and a step table with op codes 10-80, times in
seconds, preceding ops) and docs/sds2-assembly.docx (python-docx, a heading, a note and numbered
paragraphs, no times). The Markdown table (hcl8) and the numbered text (fth6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KTS5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load rail frame", "Place the rail frame in the rail jig.", "rail jig",
     "1 rail frame p7187 (base)", 15, ""),
    (20, "Insert ball cages", "Drop a ball cage into each rail of the frame.", "rail jig",
     "2 ball cages p7188", 30, "10"),
    (30, "Grease ball tracks", "Grease the ball tracks of both rails.", "grease gun",
     "1 bearing grease p7182", 20, "20"),
    (40, "Rivet tilt bracket", "Rivet the tilt bracket to the front cross member of the frame.", "rivet press",
     "1 tilt bracket p7189; 2 rivets p7190", 35, "10"),
    (50, "Insert tray carriage", "Push the tray carriage into the rails until it clicks.", "carriage insertion tool",
     "1 tray carriage p7191", 40, "30; 40"),
    (60, "Screw end stops", "Fit the two end stops at the rail ends and drive in the M6 screws.", "torque driver",
     "2 end stops p7192; 4 M6 screws p7186", 45, "50"),
    (70, "Fix keyboard plate", "Screw the keyboard plate onto the carriage.", "cordless screwdriver",
     "1 keyboard plate p7193; 4 M5 screws p7194", 50, "60"),
    (80, "Slide check", "Pull the tray out and in ten times and measure the push force.", "force gauge",
     "", 60, "70"),
]

SDS2_PARAS = [
    "Fix seat plate: lay the seat plate upside down in the seat fixture. Tool: seat fixture. "
    "Part: 1 seat plate p7195 (base).",
    "Rivet slider rails: rivet both slider rails to the underside of the seat plate. Tool: rivet press. "
    "Part: 2 slider rails p7196, 4 rivets p7190. After: 1.",
    "Press slide pads: press one slide pad into the front end of each rail. Tool: arbor press. "
    "Part: 2 slide pads p7183. After: 2.",
    "Grease rails: grease the channels of both rails. Tool: grease gun. Part: 1 bearing grease p7182. After: 2.",
    "Fit release lever: hook the release lever into the latch plate. Tool: lever pliers. "
    "Part: 1 release lever p7197. After: 1.",
    "Depth function check: move the seat through every depth position and check that the lever locks it. "
    "Tool: force gauge. After: 3, 4, 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: keyboard tray slide KTS5"])
    ws.append([])
    for row in KTS5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Seat depth slider SDS2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the rivet press setting before the first seat of the shift.")
    for text in SDS2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind221"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "kts5-routing.xlsx")
    make_docx(DOCS / "sds2-assembly.docx")
