"""Generate the Excel and PDF documents of the blind456 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qps8-routing.xlsx (openpyxl, title row and a step table with op codes 10-80, times in seconds
as numbers) and docs/bls5-work-instruction.pdf (fpdf2, heading and a ruled step table, times in minutes).
The Markdown table (bkv4) and the numbered plain-text instruction (ppc7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QPS8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load switch base", "Put the switch base into the switch nest, ports facing down.", "switch nest",
     "1 switch base p12951 (base)", 15, None),
    (20, "Place diaphragm", "Lay the rubber diaphragm over the pressure chamber of the base.", "diaphragm seating tool",
     "1 diaphragm p12952", 25, "10"),
    (30, "Set range spring", "Compress the range spring and set it on the diaphragm plate.", "spring compressor",
     "1 range spring p12953", 35, "20"),
    (40, "Install unloader valve", "Screw the unloader valve into the side port of the base.", "torque wrench",
     "1 unloader valve p12956", 50, "10"),
    (50, "Mount contact block", "Snap the contact block onto the base so the lever rests on the spring.",
     "contact alignment gauge", "1 contact block p12954", 40, "30"),
    (60, "Adjust cut-in pressure", "Turn the range screw until the contacts close at the cut-in pressure.",
     "pressure calibrator", None, 90, "40, 50"),
    (70, "Fit cover", "Put the cover on and drive in the four cover screws.", "electric screwdriver",
     "1 cover p12955; 4 M4 screws p12941", 30, "60"),
    (80, "Continuity check", "Cycle the pressure and check the contacts open and close.", "continuity tester",
     None, 20, "70"),
]

BLS5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Fix bellows housing", "Clamp the bellows housing in the housing fixture", "housing fixture",
     "1 bellows housing p12957 (base)", "0.5", ""),
    ("2", "Solder bellows capsule", "Solder the bellows capsule to the housing inlet stem", "soldering station",
     "1 bellows capsule p12958", "2", "1"),
    ("3", "Insert range spring", "Compress the range spring over the bellows plate", "spring compressor",
     "1 range spring p12953", "1", "2"),
    ("4", "Mount microswitch", "Fix the microswitch on its bracket with the two screws", "electric screwdriver",
     "1 microswitch p12959; 2 M4 screws p12941", "1.5", "1"),
    ("5", "Set switch point", "Apply pressure and turn the adjusting nut until the microswitch trips",
     "pressure calibrator", "", "3", "3; 4"),
    ("6", "Lock adjusting nut", "Tighten the lock nut on the adjusting screw", "torque wrench", "", "0.5", "5"),
    ("7", "Seal test", "Check the soldered joint for leaks under pressure", "helium leak detector", "", "2", "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "QPS8"
    ws.append(["Four-port pressure switch QPS8"])
    ws.append(["Assembly routing, compressor pressure switch with unloader valve"])
    ws.append([])
    for row in QPS8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: bellows pressure switch BLS5", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 82, 36, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in BLS5_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "qps8-routing.xlsx")
    make_pdf(DOCS / "bls5-work-instruction.pdf")
