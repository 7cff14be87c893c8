"""Generate the Word and PDF documents of the blind12 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/nst2-assembly.docx (python-docx: a heading, a note and unnumbered prose paragraphs,
no table, no times, no predecessors) and docs/shv5-work-instruction.pdf (fpdf2: a heading and a
ruled step table with step numbers, times in minutes and an After column).
The Markdown table (och4-routing.md) and the CSV routing sheet (mxt7-routing.csv) are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NST2_PARAS = [
    "Lay out side panel: lay the left side panel p3040 flat on the assembly mat with its holes facing up. "
    "The left side panel is the base part.",
    "Insert dowels: tap 8 wooden dowels p3041 into the edge holes of the side panel using a rubber mallet.",
    "Fit top and bottom panels: push the top panel p3042 and the bottom panel p3043 onto the dowels and turn "
    "4 cam locks p3044 tight using a flat-blade screwdriver.",
    "Close with right side panel: set the right side panel p3045 onto the dowels and turn 4 cam locks p3044 tight "
    "using a flat-blade screwdriver.",
    "Nail back panel: square the carcass and nail the hardboard back panel p3046 into its rebate with 12 panel pins "
    "p3047 using a tack hammer.",
    "Screw on legs: turn the carcass over and fix 4 tapered legs p3048 to the bottom panel with 4 M6 socket head "
    "screws p3006 using a hex key.",
    "Install drawer runners: screw 2 drawer runners p3049 to the inside of the side panels using an electric "
    "screwdriver.",
    "Fit drawer: slide the drawer onto the runners, then fix the drawer knob p3051 to the drawer front p3050 "
    "using a hex key.",
]

SHV5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp valve body", "Clamp the bar valve body in the soft-jaw vice, outlet up", "soft-jaw vice",
     "1 valve body p3060 (base)", "0.25", ""),
    ("2", "Insert thermostatic cartridge", "Grease the O-rings and push the thermostatic cartridge in from the hot side",
     "cartridge insertion tool", "1 thermostatic cartridge p3061; 2 O-rings p3022", "1.5", "1"),
    ("3", "Insert flow cartridge", "Grease the O-rings and push the ceramic flow cartridge in from the cold side",
     "cartridge insertion tool", "1 flow cartridge p3062; 2 O-rings p3022", "1.25", "1"),
    ("4", "Tighten retaining nuts", "Screw both cartridge retaining nuts down onto the body", "torque wrench",
     "2 retaining nuts p3063", "1", "2, 3"),
    ("5", "Press in check valves", "Press one non-return valve into each inlet port", "arbor press",
     "2 check valves p3064", "0.75", "1"),
    ("6", "Mount inlet elbows", "Wrap the threads with PTFE tape, screw in the S-union elbows and slide on the wall flanges",
     "open-end spanner", "2 S-union elbows p3065; 2 wall flanges p3066", "2", "5"),
    ("7", "Fit temperature handle", "Push the temperature handle onto the spline with the safety button at the top",
     "Torx driver", "1 temperature handle p3067; 1 safety button p3068", "1", "4"),
    ("8", "Fit flow handle", "Push the flow handle onto the flow cartridge spline and screw it down", "Torx driver",
     "1 flow handle p3069", "0.5", "4"),
    ("9", "Calibrate temperature", "Run the valve on the test rig, read the mixed outlet and re-index the temperature handle",
     "test rig", "", "3", "6, 7, 8"),
    ("10", "Final leak test", "Pressurise both inlets, check all joints for leaks and attach the test label", "test rig",
     "1 test label p3070", "2.5", "9"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Product: NST2 (bedside table)", level=1)
    doc.add_paragraph("Note: two people turn the carcass over; protect the top panel with a blanket.")
    for text in NST2_PARAS:
        doc.add_paragraph(text)
    doc.core_properties.author = "blind12"
    doc.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction WI-5 - thermostatic shower valve SHV5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 40, 85, 35, 65, 16, 12), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SHV5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "nst2-assembly.docx")
    make_pdf(DOCS / "shv5-work-instruction.pdf")
