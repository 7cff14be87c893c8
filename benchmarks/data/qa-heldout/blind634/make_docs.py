"""Generate the Word and Excel documents of the blind634 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dhm2-routing.xlsx (openpyxl, title rows and a step table with op codes 10-70,
times in seconds, predecessors) and docs/sct3-assembly.docx (python-docx, heading and
numbered paragraphs, no times, no predecessors: document order).
The Markdown table (ect6) and the numbered text (hbk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DHM2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load dropout plate", "Place the dropout plate in the dropout fixture", "dropout fixture",
     "1 dropout plate p15927 (base)", 25, ""),
    (20, "Press hanger insert", "Press the threaded hanger insert into the dropout plate", "arbor press",
     "1 threaded hanger insert p15928", 40, "10"),
    (30, "Apply threadlocker", "Dose threadlocker into the insert thread", "threadlocker dispenser",
     "1 threadlocker p15929", 15, "20"),
    (40, "Fit axle guide", "Seat the axle guide in the dropout slot", "soft-face mallet",
     "1 axle guide p15930", 30, "10"),
    (50, "Mount derailleur hanger", "Set the derailleur hanger on the plate and run in the hanger bolt",
     "torque wrench", "1 derailleur hanger p15931; 1 hanger bolt p15932", 45, "30; 40"),
    (60, "Install clamp bolts", "Fit the two clamp bolts through the plate and tighten them",
     "torque wrench", "2 M5 clamp bolts p15926", 35, "50"),
    (70, "Check hanger alignment", "Check the hanger against the alignment gauge", "alignment gauge",
     "", 60, "60"),
]

SCT3_PARAS = [
    "Clamp slider body: clamp the slider body in the holding fixture. Tool: holding fixture. "
    "Part: 1 slider body p15933 (base).",
    "Insert adjuster screw: thread the adjuster screw into the slider body. Tool: hex key set. "
    "Part: 1 adjuster screw p15934.",
    "Fit idler sprocket: set the idler sprocket on the slider stud. Tool: sprocket holder. "
    "Part: 1 idler sprocket p15935.",
    "Secure sprocket: push the pulley axle bolt through the sprocket and tighten it. Tool: torque wrench. "
    "Part: 1 pulley axle bolt p15924.",
    "Snap on cover plate: press the cover plate over the slider until both clips engage. Tool: holding fixture. "
    "Part: 1 cover plate p15936.",
    "Inspect sprocket run-out: spin the sprocket and read the run-out on the dial. Tool: dial indicator.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "DHM2"
    ws.append(["Routing sheet: derailleur hanger mount DHM2"])
    ws.append([])
    for row in DHM2_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Sliding chain tensioner SCT3 — assembly instruction", level=1)
    for text in SCT3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind634"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dhm2-routing.xlsx")
    make_docx(DOCS / "sct3-assembly.docx")
