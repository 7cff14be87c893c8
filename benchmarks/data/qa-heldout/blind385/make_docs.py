"""Generate the Excel and Word documents of the blind385 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/swj5-swivel-routing.xlsx (openpyxl: title, note line and a step table with op codes
10-60, times in minutes, no predecessor column, so the steps follow document order) and
docs/abk9-assembly.docx (python-docx: heading, a note, numbered paragraphs with After fields, no times).
The Markdown table (dsa4) and the numbered plain-text instruction (lsj7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SWJ5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)"),
    (10, "Seat swivel housing", "Place the swivel housing in the swivel nest, socket up.", "swivel nest",
     "1 swivel housing p11774 (base)", 0.5),
    (20, "Press in ball stud", "Press the ball stud into the housing socket until it snaps home.", "arbor press",
     "1 ball stud p11775", 1),
    (30, "Insert friction disc", "Drop one friction disc over the ball.", "tweezers",
     "1 friction disc p11768", 0.5),
    (40, "Torque retaining cap", "Screw the retaining cap over the ball and tighten it to the set torque.", "torque wrench",
     "1 retaining cap p11776", 1.5),
    (50, "Mount lamp socket", "Thread the lamp socket onto the stud and lock it with its ring.", "socket spanner",
     "1 lamp socket p11777", 2),
    (60, "Swivel torque test", "Turn the head through its full range and read the turning torque.", "torque gauge",
     "", 1),
]

ABK9_PARAS = [
    "Clamp base plate: clamp the weighted base plate in the base fixture. Tool: base fixture. "
    "Part: 1 base plate p11778 (base).",
    "Rivet knuckle bracket: rivet the knuckle bracket onto the base plate. Tool: rivet press. "
    "Part: 1 knuckle bracket p11779, 3 blind rivets p11763. After: 1.",
    "Route lamp cable: feed the lamp cable through the base grommet and up the knuckle. Tool: cable pull wire. "
    "Part: 1 lamp cable p11766. After: 1.",
    "Hook counter spring: hook the tension spring between the knuckle bracket and the arm stub. Tool: spring hook. "
    "Part: 1 tension spring p11761. After: 2.",
    "Fit knuckle screw: push the shoulder screw through the knuckle and tighten it. Tool: torque driver. "
    "Part: 1 shoulder screw p11765. After: 3, 4.",
    "Tilt return test: tilt the knuckle to its stop and check with the spring scale that it springs back. "
    "Tool: spring scale. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Lamp head swivel SWJ5"])
    ws.append(["Note: grease the ball lightly before step 20."])
    ws.append([])
    for row in SWJ5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Desk lamp base knuckle ABK9 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the rivet press stroke before the first piece.")
    for text in ABK9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind385"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "swj5-swivel-routing.xlsx")
    make_docx(DOCS / "abk9-assembly.docx")
