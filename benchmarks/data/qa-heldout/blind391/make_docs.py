"""Generate the Word and PDF documents of the blind391 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/clk7-assembly.docx (python-docx, heading, a note and List Number paragraphs, no times) and
docs/blk2-work-instruction.pdf (fpdf2, heading and a ruled step table, op codes 10-80, times in minutes).
The Markdown table (fks3) and the prose text (lcs5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CLK7_PARAS = [
    "Mount fitter plate: fix the fitter plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 fitter plate p11874 (base).",
    "Install lamp socket: screw the E26 lamp socket onto the threaded nipple of the fitter plate. Tool: socket wrench. "
    "Part: 1 E26 lamp socket p11875. After: 1.",
    "Mount pull chain switch: push the pull chain switch through the side hole of the fitter and tighten its ring nut. "
    "Tool: ring nut wrench. Part: 1 pull chain switch p11870, 1 ring nut p11871. After: 1.",
    "Splice socket and switch leads: strip the leads and join socket, switch and supply leads with wire nuts. "
    "Tool: wire stripper. Part: 3 wire nuts p11872. After: 2, 3.",
    "Fit plug connector: crimp the fan plug connector onto the two supply leads. Tool: wire crimper. "
    "Part: 1 plug connector p11873. After: 4.",
    "Hang glass shade: set the frosted glass shade into the fitter and tighten the three thumb screws. "
    "Tool: assembly fixture. Part: 1 frosted glass shade p11876, 3 thumb screws p11877. After: 5.",
    "Light test: screw in a test lamp, connect the plug, pull the chain and measure the light output. "
    "Tool: lux meter. After: 6.",
]

BLK2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("10", "Mount hub", "Clamp the centre hub with its three cast arms in the assembly fixture", "assembly fixture",
     "1 centre hub p11878 (base)", "0.5", ""),
    ("20", "Pull arm wires", "Pull a pair of lead wires through each of the three arms", "fish tape",
     "", "2", "10"),
    ("30", "Install candelabra sockets", "Screw a candelabra socket onto the end of each arm", "socket wrench",
     "3 candelabra sockets p11879", "1.5", "20"),
    ("40", "Mount pull chain switch", "Fit the pull chain switch in the hub side hole and tighten the ring nut",
     "ring nut wrench", "1 pull chain switch p11870; 1 ring nut p11871", "1", "10"),
    ("50", "Splice hub wiring", "Strip the arm and switch leads and join them in the hub with wire nuts",
     "wire stripper", "4 wire nuts p11872", "2", "30; 40"),
    ("60", "Fit plug connector", "Crimp the fan plug connector onto the supply leads", "wire crimper",
     "1 plug connector p11873", "1", "50"),
    ("70", "Fit glass shades", "Put a glass shade over each socket and tighten its thumb screws", "screwdriver",
     "3 frosted glass shades p11876; 9 thumb screws p11877", "1.5", "30"),
    ("80", "Final light test", "Fit test lamps, connect the plug, pull the chain and measure each arm", "lux meter",
     "", "1", "60; 70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Schoolhouse light kit CLK7 — assembly instruction", level=1)
    doc.add_paragraph("Note: check that the supply is disconnected before the light test.")
    for text in CLK7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind391"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: three-arm light kit BLK2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 38, 82, 30, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BLK2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "clk7-assembly.docx")
    make_pdf(DOCS / "blk2-work-instruction.pdf")
