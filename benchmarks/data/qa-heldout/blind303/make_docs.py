"""Generate the Word document of the blind303 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsa2-work-instruction.docx (python-docx: a heading, a note line and a step table,
times in seconds, an After column). The Markdown table (gdo4) and the numbered text (sdo3) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSA2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    ("1", "Clamp anchor plate", "Clamp the steel anchor plate in the welding fixture", "welding fixture",
     "1 anchor plate p10410 (base)", "25", ""),
    ("2", "Press bearing", "Press the flange bearing into the plate bore", "arbor press",
     "1 flange bearing p10411", "40", "1"),
    ("3", "Fit winding cone", "Slide the winding cone onto the bearing hub", "rubber mallet",
     "1 winding cone p10412", "35", "2"),
    ("4", "Insert mounting bolts", "Put the carriage bolts and hex bolts through the plate slots", "torque wrench",
     "2 carriage bolts p10413; 2 M6 hex bolts p10402", "30", "1"),
    ("5", "Tighten set screws", "Tighten the two set screws on the winding cone", "hex key",
     "2 set screws p10414", "20", "3; 4"),
    ("6", "Attach warning tag", "Tie the spring tension warning tag to the cone", "cable tie gun",
     "1 warning tag p10415", "15", "5"),
    ("7", "Torque check", "Check the torque of every bolt and set screw", "torque wrench", "", "60", "6"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Torsion spring anchor TSA2 — work instruction", level=1)
    doc.add_paragraph("Note: the spring must never be wound at this station.")
    table = doc.add_table(rows=0, cols=len(TSA2_ROWS[0]))
    table.style = "Table Grid"
    for row in TSA2_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind303"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsa2-work-instruction.docx")
