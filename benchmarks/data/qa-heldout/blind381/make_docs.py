"""Generate the Excel and PDF documents of the blind381 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dcv73-routing.xlsx (openpyxl: title rows above a routing table, op codes 10-80, times in
seconds) and docs/psd19-work-instruction.pdf (fpdf2: a title and a ruled step table, no times).
The Markdown table (tkv26) and the prose text (psk44) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DCV73_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load body", "Load the discharge valve body into the valve fixture, outlet up", "valve fixture",
     "1 discharge valve body p11706 (base)", 15, None),
    (20, "Press seat ring", "Press the stainless seat ring into the body bore until it bottoms", "arbor press",
     "1 seat ring p11707", 35, "10"),
    (30, "Insert poppet", "Set the poppet on the seat ring, stem up", "disc tweezers",
     "1 poppet p11708", 20, "20"),
    (40, "Fit poppet spring", "Put the return spring over the poppet stem", "spring hook",
     "1 return spring p11702", 25, "30"),
    (50, "Fit guide O-ring", "Roll the O-ring into the groove of the spring guide", "O-ring tool",
     "1 O-ring p11703; 1 spring guide p11709", 30, "10"),
    (60, "Screw in spring guide", "Screw the spring guide into the body over the spring and tighten it",
     "torque wrench", None, 55, "40; 50"),
    (70, "Fit compression nuts", "Thread the two compression nuts onto the inlet and outlet ports", "nut driver",
     "2 compression nuts p11710", 40, "60"),
    (80, "Back-flow test", "Blow air into the outlet and check that no air passes back to the inlet",
     "flow test bench", None, 60, "70"),
]

PSD19_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Clamp switch base", "Clamp the switch base in the switch fixture, port facing down", "switch fixture",
     "1 switch base p11711 (base)", ""),
    ("2", "Seat diaphragm", "Press the rubber diaphragm into the recess over the pressure port", "hand press",
     "1 diaphragm p11712", "1"),
    ("3", "Mount microswitch", "Screw the microswitch to the base pillar", "electric screwdriver",
     "1 microswitch p11713; 2 M3 screws p11714", "1"),
    ("4", "Insert range spring", "Drop the range spring on the diaphragm plate and thread in the adjusting screw",
     "spring hook", "1 range spring p11715; 1 adjusting screw p11716", "2"),
    ("5", "Close cover", "Put the switch cover on and drive in the four cover screws", "electric screwdriver",
     "1 switch cover p11717; 4 M3 screws p11714", "3; 4"),
    ("6", "Calibrate cut-out", "Set the cut-out pressure with the adjusting screw on the calibration rig",
     "calibration rig", "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Compressor discharge check valve DCV73"])
    ws.append(["Line 3, valve cell. All times are standard times in seconds."])
    ws.append([])
    for row in DCV73_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: diaphragm pressure switch PSD19", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 36, 80, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PSD19_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "dcv73-routing.xlsx")
    make_pdf(DOCS / "psd19-work-instruction.pdf")
