"""Generate the Excel and PDF documents of the blind672 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcc3-routing.xlsx (openpyxl: two title lines above a routing table, op codes 10-80,
times in seconds, "Preceding ops") and docs/lsc2-work-instruction.pdf (fpdf2: heading and a ruled
step table, times in minutes). The Markdown table (tcb6) and the prose text (lsk4) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCC3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load carriage body", "Place the carriage body in the carriage fixture.", "carriage fixture",
     "1 carriage body p16547 (base)", 20, ""),
    (20, "Press guide rollers", "Press the two guide rollers onto the carriage axles.", "arbor press",
     "2 guide rollers p16541", 45, "10"),
    (30, "Fit chain connector", "Join the chain end lug to the carriage with the master link connector.",
     "chain pliers", "1 chain connector p16548", 35, "20"),
    (40, "Insert release lever", "Insert the release lever and drive in the pivot pin.", "pin punch",
     "1 release lever p16542; 1 pivot pin p16543", 55, "10"),
    (50, "Attach release cord", "Thread the red release cord through the lever eye and knot it.", "hot knife",
     "1 release cord p16549", 60, "40"),
    (60, "Screw cover plate", "Set the cover plate on the carriage and drive in the three screws.", "torque driver",
     "1 cover plate p16550; 3 M5 pan screws p16546", 40, "30, 50"),
    (70, "Apply serial label", "Print the serial label and stick it on the cover plate.", "label printer",
     "1 serial label p16551", 15, "60"),
    (80, "Pull test", "Pull the release cord and record the release force.", "force gauge", "", 50, "70"),
]

LSC2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp base plate", "Clamp the bracket base plate in the bracket fixture", "bracket fixture",
     "1 base plate p16557 (base)", "0.5", ""),
    ("2", "Press cam shaft", "Press the cam shaft into the base plate bore", "arbor press",
     "1 cam shaft p16558", "1", "1"),
    ("3", "Fit adjusting cams", "Slide the two adjusting cams onto the cam shaft and lock them", "hex key",
     "2 adjusting cams p16559", "1.5", "2"),
    ("4", "Mount micro switches", "Screw the two micro switches to the base plate", "torque driver",
     "2 micro switches p16553; 4 M4 screws p16554", "2", "1"),
    ("5", "Solder switch leads", "Solder the harness leads to the switch contacts", "soldering iron",
     "", "2.5", "4"),
    ("6", "Set cam positions", "Turn each cam until it trips its switch at the marked position", "hex key",
     "", "1", "3; 5"),
    ("7", "Continuity check", "Check both switch circuits with the multimeter", "multimeter", "", "0.5", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TCC3"
    ws.append(["Routing sheet: chain drive trolley carriage TCC3"])
    ws.append(["Line 4, opener final assembly"])
    for row in TCC3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: cam limit switch bracket LSC2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in LSC2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tcc3-routing.xlsx")
    make_pdf(DOCS / "lsc2-work-instruction.pdf")
