"""Generate the Word and PDF documents of the blind564 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/abw73-assembly.docx (python-docx: heading, a note paragraph, numbered List Number
paragraphs with After:, no times) and docs/fsb83-work-instruction.pdf (fpdf2: heading and a ruled
step table with op codes 10-70, Time (s), Preceding ops). The Markdown table (tbs58) and the
numbered plain-text process (wsb46) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ABW73_PARAS = [
    "Load base plate: set the switch base plate in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 switch base plate p14749 (base).",
    "Fit diaphragm: lay the rubber diaphragm over the pressure chamber of the base plate. Tool: seating tool. "
    "Part: 1 rubber diaphragm p14750. After: 1.",
    "Mount microswitch: snap the microswitch into its bracket on the base plate. Tool: snap pliers. "
    "Part: 1 microswitch p14751. After: 1.",
    "Connect leads: crimp the two lead wires onto the microswitch terminals. Tool: crimping pliers. "
    "Part: 2 tinned lead wires p14745. After: 3.",
    "Attach air bell: set the air bell on the diaphragm and fasten it with the four screws. Tool: torque driver. "
    "Part: 1 air bell p14752, 4 stainless screws p14740. After: 2, 4.",
    "Fit cable gland: screw the cable gland into the outlet of the air bell. Tool: gland wrench. "
    "Part: 1 cable gland p14746. After: 5.",
    "Leak test: immerse the switch in the leak test tank and watch for bubbles at the bell seam. "
    "Tool: leak test tank. After: 6.",
]

FSB83_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("10", "Clamp flanged base", "Clamp the flanged base in the flange fixture", "flange fixture",
     "1 flanged base p14758 (base)", "35", ""),
    ("20", "Press inlet bushing", "Press the inlet bushing into the flange bore", "arbor press",
     "1 inlet bushing p14754", "50", "10"),
    ("30", "Fit flange gasket", "Lay the flange gasket into the groove of the flange face", "seating tool",
     "1 flange gasket p14742", "25", "10"),
    ("40", "Fit strainer screen", "Lay the strainer screen on the seat above the bushing", "seating tool",
     "1 strainer screen p14755", "30", "20"),
    ("50", "Bolt mounting bracket", "Fasten the mounting bracket to the flange with the four screws",
     "torque driver", "1 mounting bracket p14759; 4 stainless screws p14740", "65", "30; 40"),
    ("60", "Leak test", "Close the outlet, submerge the base in the leak test tank and watch for bubbles",
     "leak test tank", "", "90", "50"),
    ("70", "Visual inspection", "Check the gasket seat and gauge the bushing thread", "thread gauge", "", "20", "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Air-bell bilge pump switch ABW73 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the diaphragm free of grease and dust.")
    for text in ABW73_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind564"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: flanged strainer base FSB83", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 86, 30, 62, 16, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FSB83_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "abw73-assembly.docx")
    make_pdf(DOCS / "fsb83-work-instruction.pdf")
