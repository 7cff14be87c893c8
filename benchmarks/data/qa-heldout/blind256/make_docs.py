"""Generate the Word document of the blind256 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sfh5-work-instruction.docx (python-docx, heading, a note and a step table, times in seconds).
The Markdown table (fhd6) and the numbered plain-text document (fws2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SFH5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    ("1", "Clamp hub shell", "Clamp the flip-flop hub shell in the hub vise", "hub vise",
     "1 flip-flop hub shell p4854 (base)", "20", ""),
    ("2", "Press bearings", "Press the two 6902 cartridge bearings into the shell", "bearing press",
     "2 cartridge bearings 6902 p4841", "50", "1"),
    ("3", "Chase cog threads", "Run the thread chaser through the cog threads on both sides", "thread chaser",
     "", "60", "1"),
    ("4", "Insert axle", "Tap the solid axle through the bearings", "rubber mallet",
     "1 solid axle p4855", "30", "2"),
    ("5", "Fit axle spacers", "Slide an axle spacer onto each axle end", "cone spanner",
     "2 axle spacers p4856", "25", "4"),
    ("6", "Mount fixed cog", "Thread the fixed cog onto the fixed side and lock it with the lockring", "chain whip",
     "1 fixed cog p4857; 1 lockring p4858", "90", "3; 5"),
    ("7", "Screw on freewheel", "Grease the threads and screw the single-speed freewheel onto the free side",
     "freewheel tool", "1 single-speed freewheel p4859; 1 freehub grease p4850", "45", "6"),
    ("8", "Spin check", "Spin the hub on the truing stand and check both sides for wobble", "truing stand",
     "", "60", "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Singlespeed flip-flop hub SFH5 — work instruction", level=1)
    doc.add_paragraph("Note: use thread locker on the lockring only, never on the freewheel threads.")
    table = doc.add_table(rows=0, cols=len(SFH5_ROWS[0]))
    table.style = "Table Grid"
    for row in SFH5_ROWS:
        cells = table.add_row().cells
        for c, text in zip(cells, row):
            c.text = text
    doc.core_properties.author = "blind256"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sfh5-work-instruction.docx")
