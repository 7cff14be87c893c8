"""Generate the Excel and PDF documents of the blind405 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bpf6-routing.xlsx (openpyxl, a title block and a routing table with op codes, times in
seconds, a Preceding ops column) and docs/ppf2-work-instruction.pdf (fpdf2, heading and a ruled step
table, times in minutes). The Markdown table (spf4) and the prose instruction (ghg3) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BPF6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp bottomless body", "Clamp the bottomless portafilter body in the holding fixture.",
     "holding fixture", "1 bottomless body p12107 (base)", 20, ""),
    (20, "Deburr basket rim", "Deburr the open underside and the basket seat edge.", "deburring tool", "", 35, "10"),
    (30, "Thread handle stud", "Screw the handle stud into the body boss and torque it.", "torque wrench",
     "1 handle stud p12101", 45, "10"),
    (40, "Fit walnut handle", "Push the walnut handle over the stud and tighten the end nut.", "socket driver",
     "1 walnut handle p12108; 1 end nut p12103", 80, "30"),
    (50, "Insert retaining spring", "Snap the basket retaining spring into the inner groove.", "spring pliers",
     "1 basket retaining spring p12105", 30, "20"),
    (60, "Press in precision basket", "Press the precision basket in until the spring holds it.", "basket press",
     "1 precision basket p12109", 25, "50"),
    (70, "Laser mark serial", "Engrave the serial number on the side of the body.", "laser marker", "", 50, "40; 60"),
    (80, "Bag portafilter", "Put the portafilter in its dust bag and seal the bag.", "bag sealer",
     "1 dust bag p12110", 30, "70"),
]

PPF2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp pressurised body", "Clamp the pressurised portafilter body in the body nest", "body nest",
     "1 pressurised body p12116 (base)", "0.5", ""),
    ("2", "Thread handle stud", "Screw the handle stud into the body boss and torque it", "torque wrench",
     "1 handle stud p12101", "0.75", "1"),
    ("3", "Fit plastic handle", "Push the plastic handle over the stud until it clicks", "socket driver",
     "1 plastic handle p12117", "1", "2"),
    ("4", "Press crema valve", "Press the crema valve into the outlet bore under the body", "valve press",
     "1 crema valve p12118", "1.5", "1"),
    ("5", "Screw on double spout", "Screw the double spout over the crema valve", "spout wrench",
     "1 double spout p12104", "0.5", "4"),
    ("6", "Press in dual-wall basket", "Press the dual-wall basket into the body", "basket press",
     "1 dual-wall basket p12119", "0.5", "5"),
    ("7", "Flow test", "Lock the portafilter into the test group and check the crema valve opens", "flow test rig",
     "", "2", "3; 6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: bottomless portafilter BPF6"
    ws["A2"] = "Line: barista parts, station 4. Released by process engineering."
    for r, row in enumerate(BPF6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind405"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: pressurised portafilter PPF2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 80, 30, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PPF2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bpf6-routing.xlsx")
    make_pdf(DOCS / "ppf2-work-instruction.pdf")
