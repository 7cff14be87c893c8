"""Generate the Excel and PDF documents of the blind48 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ctr9-routing.xlsx (openpyxl: two title lines above a step table with op codes 10-80,
times in seconds as numbers, a Predecessors column) and docs/osp5-work-instruction.pdf (fpdf2:
a heading and a ruled step table, times in minutes). The Markdown table (epp4) and the numbered
plain-text instruction (idr2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CTR9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Fix rotor body", "Clamp the aluminium rotor body on the rotor fixture.", "rotor fixture",
     "1 rotor body p5321 (base)", 30, ""),
    (20, "Press hub insert", "Press the steel hub insert into the rotor bore.", "seal press",
     "1 hub insert p5322", 50, "10"),
    (30, "Fit drive pin", "Drive the drive pin through the hub insert.", "pin punch",
     "1 drive pin p5323", 25, "20"),
    (40, "Insert bucket pivots", "Insert the six pivot pins into the rotor arms.", "pin punch",
     "6 pivot pins p5324", 90, "10"),
    (50, "Hang buckets", "Hang the six swing buckets on the pivot pins.", "bucket gauge",
     "6 swing buckets p5325", 75, "40"),
    (60, "Mount lid seal", "Lay the lid O-ring in the rotor groove.", "O-ring tool",
     "1 lid O-ring p5326", 35, "30; 50"),
    (70, "Fasten lid", "Put the rotor lid on and tighten the four screws.", "torque driver",
     "1 rotor lid p5327; 4 M2 screws p5307", 60, "60"),
    (80, "Dynamic balance", "Spin the rotor on the balancing machine and record the imbalance.",
     "balancing machine", "", 120, "70"),
]


OSP5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Fix base frame", "Clamp the shaker base frame in the assembly fixture", "assembly fixture",
     "1 base frame p5361 (base)", "1", ""),
    ("2", "Mount drive motor", "Bolt the drive motor to the base frame", "torque driver",
     "1 drive motor p5362; 3 M4 screws p5345", "2", "1"),
    ("3", "Press eccentric bearing", "Press the eccentric bearing onto the counterweight shaft", "bearing press",
     "1 eccentric bearing p5363; 1 counterweight shaft p5364", "1.5", "1"),
    ("4", "Fit drive belt", "Loop the drive belt over the motor pulley and the eccentric pulley", "belt tension gauge",
     "1 drive belt p5365", "1", "2; 3"),
    ("5", "Mount platform", "Set the shaker platform on the eccentric and tighten the four screws", "torque driver",
     "1 shaker platform p5366; 4 M2 screws p5307", "2", "4"),
    ("6", "Check platform clearance", "Check the gap between platform and housing with the feeler gauge",
     "feeler gauge", "", "0.5", "5"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: orbital shaker OSP5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 44, 84, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in OSP5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Centrifuge rotor CTR9"])
    ws.append(["Swing-out rotor, 6 x 50 ml. Routing sheet, revision C."])
    ws.append([])
    for row in CTR9_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind48"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ctr9-routing.xlsx")
    make_pdf(DOCS / "osp5-work-instruction.pdf")
