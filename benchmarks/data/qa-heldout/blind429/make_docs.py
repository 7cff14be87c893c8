"""Generate the Word and PDF documents of the blind429 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fzh8-assembly.docx (python-docx: a heading, a note paragraph and a step table with
op codes 10-70 and a "Preceding ops" column, no times) and docs/wsb2-work-instruction.pdf
(fpdf2: a title and a ruled step table with step numbers, an After column, times in minutes).
The Markdown table (hdl6) and the numbered text (glb7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FZH8_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Preceding ops"),
    ("10", "Load handle profile", "Lay the extruded handle profile in the drawer handle fixture, slots up.",
     "drawer handle fixture", "1 extruded handle profile p12507 (base)", ""),
    ("20", "Clip end caps", "Snap one end cap onto each profile end until it clicks.", "soft-face mallet",
     "2 end caps p12502", "10"),
    ("30", "Insert retaining clips", "Push the two retaining clips into the rear slots of the profile.",
     "clip pliers", "2 retaining clips p12508", "10"),
    ("40", "Fit spacers", "Place one nylon spacer over each retaining clip.", "spacer jig",
     "2 nylon spacers p12509", "30"),
    ("50", "Fasten mounting plate", "Lay the steel mounting plate across both spacers and drive in the two M5 screws.",
     "torque driver", "1 mounting plate p12519; 2 M5 screws p12505", "20; 40"),
    ("60", "Pull test", "Pull the handle at 150 N and check that the clips hold.", "pull tester", "", "50"),
    ("70", "Final inspection", "Check the end-cap seating and the gap between profile and plate.", "feeler gauge",
     "", "60"),
]

WSB2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp wire frame", "Clamp the welded wire frame in the bracket fixture", "bracket fixture",
     "1 welded wire frame p12517 (base)", "0.5", ""),
    ("2", "Rivet rail hook", "Rivet the rail hook to the back of the frame with two blind rivets", "rivet gun",
     "1 rail hook p12518; 2 blind rivets p12513", "1", "1"),
    ("3", "Fit shelf pads", "Push four rubber shelf pads onto the front wire bar", "pad applicator",
     "4 rubber shelf pads p12512", "0.5", "1"),
    ("4", "Tighten hook screws", "Drive two self-tapping screws through the rail hook into the frame", "torque driver",
     "2 self-tapping screws p12514", "1.5", "2"),
    ("5", "Deburr wire ends", "File the cut wire ends at the front bar smooth", "deburring file", "", "1", "3"),
    ("6", "Load test", "Load the bracket with 15 kg on the test rig and check that the hook holds", "load test rig",
     "", "2", "4; 5"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Freezer drawer handle FZH8 — assembly routing", level=1)
    doc.add_paragraph("Note: keep the profile surface covered with its protective film until the final inspection.")
    table = doc.add_table(rows=0, cols=len(FZH8_ROWS[0]))
    table.style = "Table Grid"
    for row in FZH8_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind429"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: wire shelf bracket WSB2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 84, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in WSB2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fzh8-assembly.docx")
    make_pdf(DOCS / "wsb2-work-instruction.pdf")
