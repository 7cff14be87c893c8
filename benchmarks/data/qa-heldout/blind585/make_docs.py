"""Generate the Excel and PDF documents of the blind585 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/aks5-routing.xlsx (openpyxl: a title row, then a routing table with op codes 10-70,
standard times in minutes and a Predecessors column) and docs/grc4-work-instruction.pdf (fpdf2:
a heading and a ruled step table without predecessors, times written in seconds and minutes).
The Markdown table (sgc8) and the numbered plain-text instruction (dks2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AKS5_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Std. time (min)", "Predecessors"),
    (10, "Load shaft blank", "Clamp the steel shaft blank in the collet fixture.", "collet fixture",
     "1 steel shaft blank p15100 (base)", 0.5, None),
    (20, "Knurl shaft tip", "Roll the straight knurl on the knob end of the shaft.", "knurling tool",
     None, 1.5, "10"),
    (30, "Press panel bushing", "Press the panel bushing onto the potentiometer end of the shaft.", "arbor press",
     "1 panel bushing p15101", 0.75, "10"),
    (40, "Fit shaft coupler", "Slide the shaft coupler over the knurl and tighten its two set screws.",
     "torque driver", "1 shaft coupler p15102; 2 set screws p15103", 1, "20"),
    (50, "Thread hex nut", "Put the lock washer on the bushing and thread the hex nut on.", "nut driver",
     "1 lock washer p15104; 1 hex nut p15105", 0.5, "30; 40"),
    (60, "Grease bushing", "Inject damping grease into the bushing bore so the shaft turns smoothly.",
     "grease syringe", "1 damping grease p15106", 0.25, "50"),
    (70, "Torque check", "Measure the turning torque of the shaft with the torque gauge.", "torque gauge",
     None, 2, "60"),
]

GRC4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time"),
    ("1", "Load corner bracket", "Lay the corner bracket in the clip nest, flange down.", "clip nest",
     "1 corner bracket p15117 (base)", "20 s"),
    ("2", "Press grille studs", "Press the two grille studs into the bracket holes.", "tab press",
     "2 grille studs p15118", "1 min"),
    ("3", "Fit rubber bumpers", "Push a rubber bumper onto each grille stud.", "bumper tool",
     "2 rubber bumpers p15114", "30 s"),
    ("4", "Drive mounting screws", "Drive the two mounting screws through the bracket into the baffle corner.",
     "torque driver", "2 mounting screws p15115", "1.5 min"),
    ("5", "Apply batch label", "Print the batch label and stick it on the bracket flange.", "label printer",
     "1 batch label p15119", "15 s"),
    ("6", "Visual inspection", "Check studs, bumpers and screw heads under the inspection lamp.", "inspection lamp",
     "", "45 s"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: amplifier knob shaft AKS5"
    for r, row in enumerate(AKS5_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 44, 16, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind585"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: grille corner clip GRC4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 96, 32, 60, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in GRC4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "aks5-routing.xlsx")
    make_pdf(DOCS / "grc4-work-instruction.pdf")
