"""Generate the Excel and PDF documents of the blind93 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wbw6_routing.xlsx (openpyxl: a merged title row, then an op-code step table with
Time (s) as numbers and a Predecessors column; a second sheet with notes only) and
docs/sgn4-work-instruction.pdf (fpdf2: heading, a note line, a ruled step table, times in minutes).
The Markdown table (hrc7) and the numbered plain text (bsp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WBW6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Place rim half", "Lay the inner rim half in the wheel fixture, valve hole up.", "wheel fixture",
     "1 inner rim half p8220 (base)", 20, ""),
    (20, "Press hub bearings", "Press a ball bearing into each end of the wheel hub.", "bearing press",
     "1 wheel hub p8221; 2 ball bearings p8222", 45, ""),
    (30, "Fit tyre and tube", "Lay the inner tube into the tyre, pass the valve through and set the tyre on the rim half.",
     "tyre lever", "1 tyre p8223; 1 inner tube p8224", 60, "10"),
    (40, "Insert hub", "Set the hub with its bearings into the centre bore of the rim half.", "rubber mallet",
     "", 30, "10, 20"),
    (50, "Close rim", "Put the outer rim half on and bolt both rim halves together crosswise.", "socket wrench",
     "1 outer rim half p8225; 4 M8 bolts p8226; 4 M8 lock nuts p8209", 90, "30, 40"),
    (60, "Inflate tyre", "Inflate the tube through the valve to 2.5 bar.", "tyre inflator", "", 40, "50"),
    (70, "Fit spacer tubes", "Push a spacer tube into each side of the hub bore.", "rubber mallet",
     "2 spacer tubes p8227", 25, "50"),
    (80, "Final check", "Spin the wheel on its axle and check run-out and tyre seating.", "run-out gauge", "", 35,
     "60, 70"),
]

SGN4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Place gun body", "Set the gun body in the nest fixture", "nest fixture", "1 gun body p8260 (base)", "0.5", ""),
    ("2", "Insert valve stem", "Push the valve stem with its two O-rings into the body bore", "O-ring tool",
     "1 valve stem p8261; 2 O-rings p8262", "1", "1"),
    ("3", "Fit valve spring", "Drop the valve spring onto the stem end", "spring tweezers", "1 valve spring p8263",
     "0.5", "2"),
    ("4", "Mount trigger", "Set the trigger in the grip and press the trigger pin through", "pin press",
     "1 trigger p8264; 1 trigger pin p8265", "1", "1"),
    ("5", "Screw on nozzle head", "Screw the pattern nozzle head onto the body front", "strap wrench",
     "1 nozzle head p8266", "1.5", "3"),
    ("6", "Fit quick connector", "Wrap the inlet thread with PTFE tape and screw in the quick connector",
     "open-end wrench", "1 quick connector p8211; 1 PTFE tape p8267", "1", "4"),
    ("7", "Spray test", "Connect to the water supply and try all spray patterns and the trigger lock",
     "leak test rig", "", "2", "5; 6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Wheelbarrow wheel WBW6 (16 in pneumatic, rev. C)"
    ws.merge_cells("A1:G1")
    for r, row in enumerate(WBW6_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Torque for the rim bolts: see the wheel drawing. Tyre pressure max 2.5 bar."
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: hose spray gun SGN4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: grease the O-rings with silicone grease before step 2.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SGN4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wbw6_routing.xlsx")
    make_pdf(DOCS / "sgn4-work-instruction.pdf")
