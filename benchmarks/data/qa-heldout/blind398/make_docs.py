"""Generate the Excel and PDF documents of the blind398 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mcs9-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-70 and a Predecessors column, no times) and docs/bgr6-work-instruction.pdf (fpdf2: a title,
a note line and a ruled step table, times in seconds).
The Markdown table (sdr4) and the prose text (msp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MCS9_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Predecessors"),
    (10, "Cut corner profiles", "Cut the two corner seal profiles to length at 45 degrees.", "mitre cutter",
     "2 corner seal profiles p11997 (base)", ""),
    (20, "Insert magnet strips", "Slide one magnet strip into each profile.", "insertion roller",
     "2 magnet strips p11991", "10"),
    (30, "Join with corner connector", "Push the corner connector into both mitred ends to form the 90 degree corner.",
     "rubber mallet", "1 corner connector p11998", "20"),
    (40, "Apply adhesive tape", "Stick the double-sided adhesive tape along the back of both profiles.",
     "tape applicator", "1 adhesive tape p11999", "10"),
    (50, "Fit end caps", "Press an end cap onto each open profile end.", "arbor press", "2 end caps p11992", "30"),
    (60, "Test magnetic pull", "Check the holding force at the corner with the pull gauge.", "pull gauge", "", "40; 50"),
    (70, "Final inspection", "Inspect the corner gap and the tape adhesion.", "feeler gauge", "", "60"),
]

BGR6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    ("1", "Place guide bracket", "Place the stainless guide bracket in the bracket nest", "bracket nest",
     "1 guide bracket p11988 (base)", "15", ""),
    ("2", "Press wheel bearing", "Press one ball bearing into the guide wheel", "arbor press",
     "1 guide wheel p11989; 1 ball bearing p11981", "35", "1"),
    ("3", "Fit shoulder screw", "Pass the shoulder screw through the wheel and the bracket", "hex key",
     "1 shoulder screw p11994", "25", "2"),
    ("4", "Tighten lock nut", "Screw the lock nut onto the shoulder screw and torque it", "torque wrench",
     "1 lock nut p11995", "30", "3"),
    ("5", "Clip cover cap", "Clip the cover cap over the lock nut", "clip pliers", "1 cover cap p11996", "10", "4"),
    ("6", "Spin check", "Spin the wheel on the test rig and check it for wobble", "roller test rig", "", "45", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing: magnetic corner seal MCS9"])
    ws.append(["Note: handle the magnet strips away from the steel benches."])
    ws.append([])
    for row in MCS9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEF", (6, 28, 70, 18, 36, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: bottom guide roller BGR6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 8, "Note: grease the wheel bore before pressing.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 40, 80, 32, 64, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BGR6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "mcs9-routing.xlsx")
    make_pdf(DOCS / "bgr6-work-instruction.pdf")
