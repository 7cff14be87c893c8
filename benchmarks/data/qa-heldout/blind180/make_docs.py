"""Generate the Word and Excel documents of the blind180 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/kst44-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/thl63-routing.xlsx (openpyxl, one sheet with a step
table, times in minutes). The Markdown table (fzl27) and the numbered text (skc51) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KST44_PARAS = [
    "Clamp stand bracket: clamp the stand bracket in the bench vise. Tool: bench vise. "
    "Part: 1 stand bracket p6360 (base).",
    "Press pivot bushing: press the pivot bushing into the bracket bore. Tool: arbor press. "
    "Part: 1 pivot bushing p6361.",
    "Attach stand leg: set the stand leg on the bushing and tighten the shoulder bolt. Tool: torque driver. "
    "Part: 1 stand leg p6362, 1 shoulder bolt p6363.",
    "Hook detent spring: hook the detent spring between the leg and the bracket. Tool: spring hook. "
    "Part: 1 detent spring p6364.",
    "Fit rubber foot: push the rubber foot onto the end of the leg. Tool: rubber mallet. "
    "Part: 1 rubber foot p6365.",
    "Swing test: swing the leg out and back ten times and check that it snaps into both positions. "
    "Tool: detent force gauge.",
]

THL63_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Mount throttle housing", "Place the throttle housing in the nest", "throttle nest",
     "1 throttle housing p6370 (base)", 0.5, None),
    (2, "Insert hall sensor", "Push the hall sensor board into the housing slot", "ESD tweezers",
     "1 hall sensor board p6371", 1, "1"),
    (3, "Fit thumb paddle", "Set the thumb paddle on its seat and press in the pivot pin", "arbor press",
     "1 thumb paddle p6372; 1 paddle pivot pin p6373", 1.5, "1"),
    (4, "Hook paddle spring", "Hook the return spring onto the paddle", "spring hook",
     "1 return spring p6343", 0.5, "3"),
    (5, "Close cover", "Fit the cover and drive in the three screws", "torque driver",
     "1 throttle cover p6374; 3 M3 screws p6375", 1, "2; 4"),
    (6, "Seal cable exit", "Shrink the sleeve over the cable exit", "heat gun",
     "1 shrink sleeve p6354", 2, "5"),
    (7, "Signal test", "Sweep the paddle and check the output voltage", "throttle tester", None, 1.5, "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Scooter kickstand KST44 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses at this station.")
    for text in KST44_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind180"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "THL63"
    ws.append(["Routing: scooter thumb throttle THL63"])
    ws.append([])
    for row in THL63_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "kst44-assembly.docx")
    make_xlsx(DOCS / "thl63-routing.xlsx")
