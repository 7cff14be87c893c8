"""Generate the Word document of the blind321 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sba2-assembly.docx (python-docx: heading, a note line, one step table with op codes
10-80, times in seconds, a Preceding ops column). The Markdown table (rtp4) and the numbered
plain-text instruction (ttp6, no times, no predecessors) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SBA2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Clamp brake pedal", "Clamp the brake pedal plate in the brake fixture.", "brake fixture",
     "1 brake pedal plate p10707 (base)", "20", ""),
    ("20", "Insert arm axle", "Push the arm axle through the pedal bore.", "pin press",
     "1 arm axle p10708", "35", "10"),
    ("30", "Mount brake arms", "Slide the left and right brake arms onto the axle.", "arm jig",
     "2 brake arms p10709", "50", "20"),
    ("40", "Fit torsion spring", "Hook the torsion spring into the pedal seat.", "spring hook",
     "1 torsion spring p10710", "45", "10"),
    ("50", "Secure axle clips", "Snap a retaining clip onto each end of the axle.", "circlip pliers",
     "2 retaining clips p10711", "30", "30"),
    ("60", "Attach mounting plate", "Screw the mounting plate to the pedal with two screws.", "torque driver",
     "1 mounting plate p10712; 2 Torx screws M4 p10718", "40", "40; 50"),
    ("70", "Push on arm caps", "Push a rubber cap onto each brake arm tip.", "cap press",
     "2 rubber arm caps p10713", "25", "60"),
    ("80", "Brake function test", "Step the pedal down twenty times and check that both arms spring back.",
     "brake test rig", "", "60", "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ski brake arm SBA2 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the axle bore before op 20.")
    table = doc.add_table(rows=0, cols=len(SBA2_ROWS[0]))
    table.style = "Table Grid"
    for row in SBA2_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind321"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sba2-assembly.docx")
