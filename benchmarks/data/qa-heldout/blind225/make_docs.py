"""Generate the Word document of the blind225 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/htg8-assembly.docx (python-docx: a heading, a note line and one step table with
op codes 10-70, times in seconds, After codes). The Markdown table (bfh4) and the numbered
plain-text instruction (lbc2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HTG8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    ("10", "Load guard body", "Place the moulded tip guard body in the guard nest.", "guard nest",
     "1 guard body p7286 (base)", "15", ""),
    ("20", "Set rivet nuts", "Set the four rivet nuts in the mounting holes of the guard.", "rivet nut tool",
     "4 rivet nuts p7287", "60", "10"),
    ("30", "Clip tip protector", "Clip the rubber tip protector onto the front end of the guard.", "snap fixture",
     "1 tip protector p7288", "20", "10"),
    ("40", "Mount clamp bracket", "Screw the clamp bracket onto the rivet nuts.", "torque driver",
     "1 clamp bracket p7289; 2 M5 screws p7290", "40", "20"),
    ("50", "Fit retaining strap", "Thread the retaining strap through the bracket and the protector.",
     "strap tensioner", "1 retaining strap p7291", "35", "30; 40"),
    ("60", "Apply warning label", "Stick the warning label on the top face of the guard.", "label printer",
     "1 warning label p7292", "10", "50"),
    ("70", "Final inspection", "Check the fit on the blade dummy and the bracket torque.", "fit gauge",
     "", "30", "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hedge cutter tip guard HTG8 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the blade dummy.")
    table = doc.add_table(rows=0, cols=len(HTG8_ROWS[0]))
    table.style = "Table Grid"
    for row in HTG8_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind225"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "htg8-assembly.docx")
