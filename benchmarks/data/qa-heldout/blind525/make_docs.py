"""Generate the Word document of the blind525 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ssh9-assembly.docx (python-docx: heading, a note paragraph and a step table, times mixed
seconds / minutes / m:ss). The Markdown table (swh21), the CSV routing sheet (sbp7) and the numbered
plain-text list (fbp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SSH9_ROWS = [
    ("No.", "Operation", "Description", "Tool", "Parts", "Time", "Predecessors"),
    ("1", "Clamp swivel housing", "Clamp the swivel housing in the hub fixture.", "hub fixture",
     "1 swivel housing p14114 (base)", "15 s", ""),
    ("2", "Press bearings", "Press the two sealed ball bearings into the housing bore, one from each side.",
     "arbor press", "2 sealed ball bearings p14101", "50 s", "1"),
    ("3", "Insert swivel stem", "Push the swivel stem through both bearings.", "sleeve mandrel",
     "1 swivel stem p14115", "0:40", "2"),
    ("4", "Mount caster fork", "Set the caster fork on the stem and fasten it with two screws.", "torque driver",
     "1 caster fork p14116; 2 self-tapping screws p14106", "1.5 min", "3"),
    ("5", "Press dust cap", "Press the dust cap over the top bearing.", "arbor press",
     "1 dust cap p14104", "30 s", "2"),
    ("6", "Swivel check", "Turn the fork through a full circle and check that it swivels freely.", "swivel gauge",
     "", "1 min", "4; 5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stroller swivel wheel hub SSH9 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the bearing bore before step 2.")
    table = doc.add_table(rows=0, cols=len(SSH9_ROWS[0]))
    table.style = "Table Grid"
    for row in SSH9_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind525"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ssh9-assembly.docx")
